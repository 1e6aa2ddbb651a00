import { basicEffect } from './basic';

export const motionPathEffect = basicEffect('motionPath', 'Motion Path', 'Moves the object along a 3D spline.', 'M2 16 C 6 2, 10 2, 12 10 S 17 16, 18 4', '#3b82c4');
