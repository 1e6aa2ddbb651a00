import { basicEffect } from './basic';

export const rotateEffect = basicEffect('rotate', 'Rotate', 'Turns it from a start to an end rotation.', 'M16 10 a6 6 0 1 1 -2 -4.5 M14 2 v4 h-4', '#d08a1e');
