// fast-check arbitraries for the invertibility properties: motion paths as the path editor makes
// them (freeform vertices, the parametric shapes of engine/path-shapes.ts), clip parameters drawn
// from the registry's zod schemas (their ranges are the inspector's), and clip layouts of the
// lattice presets on one object.
import fc from 'fast-check';
import { z } from 'zod/mini';
import { isWholeNumber, rangeOf } from '../../../src/ui/fields/ranges';
import { clipParamsSchema, type ActionType, type Stylization } from '../../../src/engine/registry';
import { SHAPE_KINDS, shapeSchema, type ShapeKind } from '../../../src/engine/path-shapes';
import { EASINGS } from '../../../src/engine/schema';
import { object, track, type Raw } from './scene';

export const DURATION = 4;

/**
 * Uniform in [lo, hi], both ends included. (fc.double leans towards its bounds and towards tiny
 * magnitudes, 1e-300 and the like, which a slider never gives.)
 */
export const uniform = (lo: number, hi: number) => fc.integer({ min: 0, max: 1 << 30 }).map((n) => lo + ((hi - lo) * n) / (1 << 30));
/** Log-uniform in [lo, hi] (lo > 0): sizes and factors spread over their orders of magnitude. */
const logUniform = (lo: number, hi: number) => uniform(Math.log(lo), Math.log(hi)).map(Math.exp);

/**
 * A number in the schema's range: log-uniform over a positive range of several decades, else
 * uniform; coordinates (±1e5) mostly near the object and, `far`, sometimes anywhere.
 */
function numberIn(schema: z.ZodMiniNumber, far: boolean, near = 3): fc.Arbitrary<number> {
  const range = rangeOf(schema);
  const lo = Number.isFinite(range.min) ? range.min : -near;
  const hi = Number.isFinite(range.max) ? range.max : near;
  const integer = isWholeNumber(schema);
  if (integer) return fc.integer({ min: Math.ceil(lo), max: Math.floor(hi) });
  if (lo > 0 && hi / lo > 100) return logUniform(lo, hi);
  if (hi - lo > 1000) return far ? fc.oneof({ weight: 4, arbitrary: uniform(-near, near) }, { weight: 1, arbitrary: uniform(lo, hi) }) : uniform(-near, near);
  return uniform(lo, hi);
}

function valueIn(schema: z.ZodMiniType, far = true): fc.Arbitrary<unknown> | null {
  let inner: z.ZodMiniType = schema;
  while (inner instanceof z.ZodMiniDefault || inner instanceof z.ZodMiniOptional) inner = inner.def.innerType as z.ZodMiniType;
  if (inner instanceof z.ZodMiniNumber) return numberIn(inner, far);
  if (inner instanceof z.ZodMiniBoolean) return fc.boolean();
  if (inner instanceof z.ZodMiniEnum) return fc.constantFrom(...(inner.options as unknown[]));
  if (inner instanceof z.ZodMiniTuple) return fc.tuple(...(inner.def.items as z.ZodMiniType[]).map((item) => valueIn(item, far)!));
  return null; // ids and the like are the layout's to give
}

/** Parameters of a clip of `effect` running `action`, each within its schema's range (points near the object unless `far`). */
export function paramsOf(effect: Stylization, action: ActionType, fixed: Raw = {}, far = true): fc.Arbitrary<Raw> {
  const shape = clipParamsSchema(effect, action).shape as Record<string, z.ZodMiniType>;
  const fields: Record<string, fc.Arbitrary<unknown>> = {};
  for (const [key, field] of Object.entries(shape)) {
    const value = key in fixed ? fc.constant(fixed[key]) : valueIn(field, far);
    if (value) fields[key] = value;
  }
  return fc.record(fields);
}

const easing = fc.record({ mode: fc.constantFrom(...EASINGS), startSpeed: uniform(0, 10), endSpeed: uniform(0, 10) });
const smoothness = fc.oneof(fc.constant(0), fc.constant(1), uniform(0, 1));
const point = fc.tuple(uniform(-3, 3), uniform(-3, 3), uniform(-3, 3));

/** A freeform path of random vertices, or a parametric shape with random parameters (restore makes its vertices). */
export const pathArbitrary: fc.Arbitrary<Raw> = fc.oneof(
  fc.record({ points: fc.array(point, { minLength: 2, maxLength: 8 }), smoothness, closed: fc.boolean() }).map((p) => ({ id: 'p', name: 'p', ...p })),
  fc.constantFrom(...SHAPE_KINDS).chain((kind: ShapeKind) => {
    const option = shapeSchema.def.options.find((o) => o.shape.kind.def.values[0] === kind)!;
    const fields: Record<string, fc.Arbitrary<unknown>> = { kind: fc.constant(kind) };
    for (const [key, field] of Object.entries(option.shape as Record<string, z.ZodMiniType>)) {
      if (key === 'kind') continue;
      fields[key] = key === 'position' ? point : valueIn(field)!;
    }
    return fc.tuple(fc.record(fields), smoothness).map(([shape, s]) => ({ id: 'p', name: 'p', points: [[0, 0, 0], [1, 0, 0]], shape, smoothness: s }));
  }),
);

const MODELS = ['duck', 'fish', 'ball', 'box', 'cylinder', 'cone', 'torus', 'capsule'] as const;

export const objectArbitrary = fc
  .record({
    model: fc.constantFrom(...MODELS),
    rotation: fc.tuple(uniform(-180, 180), uniform(-180, 180), uniform(-180, 180)),
    scale: fc.tuple(logUniform(0.05, 20), logUniform(0.05, 20), logUniform(0.05, 20)),
  })
  .map(({ model, rotation, scale }) => object('o', model, { rotation, scale }));

/** The time span of a clip inside the scene. */
const span = fc.tuple(uniform(0, DURATION - 0.1), uniform(0.1, DURATION)).map(([start, length]) => ({ start, duration: Math.min(length, DURATION - start) }));

function clips(effect: Stylization, action: ActionType, count: { min: number; max: number }, fixed: Raw = {}, far = true): fc.Arbitrary<Raw[]> {
  return fc.array(fc.record({ span, params: paramsOf(effect, action, fixed, far), direction: fc.constantFrom('forward', 'reverse'), easing }), { minLength: count.min, maxLength: count.max })
    .map((list) => list.map((c, n) => ({ id: `${effect}-${n}`, ...c.span, direction: c.direction, easing: c.easing, params: c.params })));
}

/** The motion path clip (over most of the scene) and a random subset of arc, squash and stretch, follow through, bend and scale tracks. */
export const layoutArbitrary: fc.Arbitrary<Raw> = fc
  .record({
    object: objectArbitrary,
    path: pathArbitrary,
    motion: clips('motionPath', 'motionPath', { min: 1, max: 1 }, { pathId: 'p' }),
    arc: fc.option(clips('arc', 'arc', { min: 1, max: 2 }), { nil: undefined }),
    squash: fc.option(clips('squashStretch', 'scale', { min: 1, max: 4 }), { nil: undefined }),
    follow: fc.option(clips('followThrough', 'bend', { min: 1, max: 2 }), { nil: undefined }),
    bend: fc.option(clips('bend', 'bend', { min: 1, max: 2 }), { nil: undefined }),
    scale: fc.option(clips('scale', 'scale', { min: 1, max: 2 }), { nil: undefined }),
  })
  .map((l) => ({
    format: 'sway-scene',
    version: 1,
    settings: { fps: 30, duration: DURATION },
    objects: [l.object],
    paths: [l.path],
    tracks: [
      track('m', 'motionPath', 'o', l.motion),
      ...(l.squash ? [track('sq', 'squashStretch', 'o', l.squash)] : []),
      ...(l.follow ? [track('f', 'followThrough', 'o', l.follow)] : []),
      ...(l.bend ? [track('b', 'bend', 'o', l.bend)] : []),
      ...(l.scale ? [track('s', 'scale', 'o', l.scale)] : []),
      ...(l.arc ? [track('a', 'arc', 'o', l.arc)] : []),
    ],
  }));

/**
 * A layout whose document is continuous in time by construction (the jumps a document may ask for
 * left out): the motion path clip spans the scene; bend and scale clips start at rest (Forward,
 * Start Scale 1) and hold their end; squash and stretch clips come in chains, stretch » then
 * squash then stretch «, each starting where the one before ends (paper §5.2); arc and follow
 * through fade in and out by their own curves.
 */
export const continuousLayoutArbitrary: fc.Arbitrary<Raw> = fc
  .record({
    object: objectArbitrary,
    path: pathArbitrary,
    motion: clips('motionPath', 'motionPath', { min: 1, max: 1 }, { pathId: 'p' }, false),
    arc: fc.option(clips('arc', 'arc', { min: 1, max: 2 }, {}, false), { nil: undefined }),
    follow: fc.option(clips('followThrough', 'bend', { min: 1, max: 2 }, {}, false), { nil: undefined }),
    bend: fc.option(clips('bend', 'bend', { min: 1, max: 1 }, { againstMotion: false }, false), { nil: undefined }),
    scale: fc.option(clips('scale', 'scale', { min: 1, max: 1 }, { startScale: [1, 1, 1] }, false), { nil: undefined }),
    squash: fc.option(fc.tuple(uniform(0, DURATION - 1.5), uniform(0.25, 0.5), uniform(0.25, 0.5), uniform(0.25, 0.5), paramsOf('squashStretch', 'scale', { squashOrStretch: 'stretch' }, false), paramsOf('squashStretch', 'scale', { squashOrStretch: 'squash' }, false), paramsOf('squashStretch', 'scale', { squashOrStretch: 'stretch' }, false), easing), { nil: undefined }),
  })
  .map((l) => {
    let squash: Raw[] | undefined;
    if (l.squash) {
      const [start, a, b, c, stretch, squashParams, rebound, ease] = l.squash;
      // One Scale Axis and centre for the chain, as a bounce has.
      const shared = { scaleAxis: stretch.scaleAxis, scaleCenter: stretch.scaleCenter, scaleCenterPoint: stretch.scaleCenterPoint };
      squash = [
        { id: 'st', start, duration: a, direction: 'forward', easing: ease, params: { ...stretch, ...shared } },
        { id: 'sq', start: start + a, duration: b, direction: 'forward', easing: ease, params: { ...squashParams, ...shared } },
        { id: 'rb', start: start + a + b, duration: c, direction: 'reverse', easing: ease, params: { ...rebound, ...shared } },
      ];
    }
    // A polyline (Smoothness 0, paper §4.1: straight segments) has corners, where the velocity
    // turns at once, and with it Is Rotate To Path's frame and whatever follows the motion (follow
    // through, a bend by speed): none of them on a polyline.
    // (And nearly so: at Smoothness 0.01 a vertex is a corner for a 1e-6 s step.)
    const polyline = (l.path.smoothness as number) < 0.05;
    const still = polyline || squash !== undefined;
    const motion = l.motion.map((c) => ({ ...c, start: 0, duration: DURATION, direction: 'forward', params: { ...(c.params as Raw), ...(polyline ? { rotateToPath: false } : {}) } }));
    const forward = (list: Raw[] | undefined): Raw[] | undefined => list?.map((c) => ({ ...c, direction: 'forward' }));
    return {
      format: 'sway-scene',
      version: 1,
      settings: { fps: 30, duration: DURATION },
      objects: [l.object],
      paths: [l.path],
      tracks: [
        track('m', 'motionPath', 'o', motion),
        ...(squash ? [track('sq', 'squashStretch', 'o', squash)] : []),
        // A squash's pause stops the motion at once too (paper §5.2: Bounce Off Speed sets the
        // slope into it, the pause is flat; squash-stretch.ts's pauses).
        ...(l.follow && !still ? [track('f', 'followThrough', 'o', l.follow)] : []),
        ...(l.bend ? [track('b', 'bend', 'o', forward(l.bend)!.map((c: Raw) => (still ? { ...c, params: { ...(c.params as Raw), bySpeed: false } } : c)))] : []),
        ...(l.scale ? [track('s', 'scale', 'o', forward(l.scale)!)] : []),
        ...(l.arc ? [track('a', 'arc', 'o', l.arc)] : []),
      ],
    };
  });
