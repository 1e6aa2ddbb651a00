// Animation node curve edits (store/curve-edits.ts), paper §5.1.1: end points anchored at (0, 0)
// and (1, 1) for presets; interior points move between their neighbours; adding a point keeps the shape.
import { describe, expect, it } from 'vitest';
import { evaluateCurve, packCurve, DEFAULT_CURVE } from '../../src/engine/curve';
import { addCurvePoint, MIN_POINT_GAP, moveCurvePoint, removeCurvePoint, setCurveTangent } from '../../src/store/curve-edits';

const three = [
  { time: 0, value: 0, inTangent: 0, outTangent: 1 },
  { time: 0.5, value: 0.8, inTangent: 0.5, outTangent: 0.5 },
  { time: 1, value: 1, inTangent: 1, outTangent: 0 },
];

describe('curve edits', () => {
  it('holds a preset’s end points at (0, 0) and (1, 1); a custom curve’s ends move in value only', () => {
    expect(moveCurvePoint(three, 0, 0.3, 0.4, { holdEnds: true })[0]).toEqual(three[0]);
    expect(moveCurvePoint(three, 2, 0.7, 0.2, { holdEnds: true })[2]).toEqual(three[2]);
    expect(moveCurvePoint(three, 2, 0.7, 0.2, { holdEnds: false })[2]).toMatchObject({ time: 1, value: 0.2 });
  });

  it('keeps an interior point between its neighbours', () => {
    expect(moveCurvePoint(three, 1, 1.4, 2, { holdEnds: true })[1]).toMatchObject({ time: 1 - MIN_POINT_GAP, value: 2 });
    expect(moveCurvePoint(three, 1, -1, 0, { holdEnds: true })[1]!.time).toBe(MIN_POINT_GAP);
  });

  it('adds a point on the curve without changing its shape, and removes interior points only', () => {
    const { points, index } = addCurvePoint(three, 0.25);
    expect(index).toBe(1);
    for (let t = 0; t <= 1; t += 0.05) expect(evaluateCurve(packCurve(points), t)).toBeCloseTo(evaluateCurve(packCurve(three), t), 9);
    expect(removeCurvePoint(points, 1)).toEqual(three);
    expect(removeCurvePoint(three, 0)).toEqual(three);
    expect(removeCurvePoint(three, 2)).toEqual(three);
    expect(addCurvePoint(DEFAULT_CURVE, 0.001).index).toBe(-1); // too close to an end
  });

  it('sets both sides of a tangent together, or one side when broken', () => {
    expect(setCurveTangent(three, 1, 'out', 3)[1]).toMatchObject({ inTangent: 3, outTangent: 3 });
    expect(setCurveTangent(three, 1, 'in', -2, true)[1]).toMatchObject({ inTangent: -2, outTangent: 0.5 });
  });
});
