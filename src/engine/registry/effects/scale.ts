import { basicEffect } from './basic';

export const scaleEffect = basicEffect('scale', 'Scale', 'Grows or shrinks it from a chosen centre.', 'M4 4 h12 v12 h-12 z M8 8 h4 v4 h-4 z', '#2f9e76');
