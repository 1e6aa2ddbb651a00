import { basicEffect } from './basic';

export const bendEffect = basicEffect('bend', 'Bend', 'Bends its shape along a direction.', 'M4 18 C 4 8, 8 4, 16 3 M8 18 C 8 11, 11 8, 16 7', '#b5579a');
