// paper §4.1 "Motion path": a freeform shape and 8 parametric shapes (star, circle, polygon, arc,
// ellipse, rectangle, helix, line) with adjustable parameters, and Sway's own ninth, the bounce. A shape is data in the document; its
// parameters generate the path's vertices (io/restore regenerates them, so stored vertices of a
// shape are never trusted). Shapes lie in the ground (XZ) plane around their position, the helix
// rising along +Y, the line and the bounce along X), then turn by their rotation (degrees, XYZ like objects).
import { Euler, Vector3 } from 'three';
import { z } from 'zod/mini';
import { MAX_COORDINATE, rangedVec3, vec3, type Vec3 } from './schema-parts';

const size = (fallback: number) => z._default(z.number().check(z.minimum(0.01), z.maximum(1000)), fallback);
const angle = (fallback: number) => z._default(z.number().check(z.minimum(-720), z.maximum(720)), fallback);
const count = (min: number, max: number, fallback: number) => z._default(z.int().check(z.minimum(min), z.maximum(max)), fallback);
const placement = {
  /** The shape's centre (a line's midpoint, a helix's base centre). */
  position: z._default(vec3, [0, 0, 0]),
  /** Euler angles in degrees, XYZ order. */
  rotation: z._default(rangedVec3(-720, 720), [0, 0, 0]),
};

export const shapeSchema = z.discriminatedUnion('kind', [
  z.object({ kind: z.literal('star'), ...placement, radius: size(1.5), innerRadius: size(0.7), points: count(3, 50, 5) }),
  z.object({ kind: z.literal('circle'), ...placement, radius: size(1.5) }),
  z.object({ kind: z.literal('polygon'), ...placement, radius: size(1.5), sides: count(3, 100, 6) }),
  z.object({ kind: z.literal('arc'), ...placement, radius: size(1.5), startAngle: angle(0), endAngle: angle(180) }),
  z.object({ kind: z.literal('ellipse'), ...placement, radiusX: size(2), radiusZ: size(1) }),
  z.object({ kind: z.literal('rectangle'), ...placement, width: size(3), depth: size(2) }),
  z.object({ kind: z.literal('helix'), ...placement, radius: size(1), height: size(3), turns: z._default(z.number().check(z.minimum(0.1), z.maximum(50)), 3) }),
  z.object({ kind: z.literal('line'), ...placement, length: size(3) }),
  z.object({
    kind: z.literal('bounce'),
    ...placement,
    bounces: count(1, 50, 3),
    /** The first hop's height. */
    height: size(1.5),
    /** The share of its height each hop keeps from the one before (a coefficient of restitution squared). */
    keep: z._default(z.number().check(z.minimum(0.05), z.maximum(1)), 0.5),
    length: size(4),
  }),
]);
export type PathShape = z.infer<typeof shapeSchema>;
export type ShapeKind = PathShape['kind'];
export const SHAPE_KINDS = ['bounce', 'star', 'circle', 'polygon', 'arc', 'ellipse', 'rectangle', 'helix', 'line'] as const satisfies readonly ShapeKind[];

/** An inspector field of a shape parameter; its range comes from the shape's schema. */
export interface ShapeField {
  key: string;
  label: string;
  step: number;
  unit?: string;
  /** The inspector's upper end, when below the schema's (a slider to 1000 units is no use). */
  max?: number;
}

export const SHAPES: Readonly<Record<ShapeKind, { label: string; closed: boolean; smoothness: number; fields: readonly ShapeField[] }>> = {
  star: { label: 'Star', closed: true, smoothness: 0, fields: [
    { key: 'radius', label: 'Radius', max: 20, step: 0.05 }, { key: 'innerRadius', label: 'Inner Radius', max: 20, step: 0.05 }, { key: 'points', label: 'Points', step: 1 },
  ] },
  circle: { label: 'Circle', closed: true, smoothness: 1, fields: [{ key: 'radius', label: 'Radius', max: 20, step: 0.05 }] },
  polygon: { label: 'Polygon', closed: true, smoothness: 0, fields: [{ key: 'radius', label: 'Radius', max: 20, step: 0.05 }, { key: 'sides', label: 'Sides', max: 32, step: 1 }] },
  arc: { label: 'Arc', closed: false, smoothness: 1, fields: [
    { key: 'radius', label: 'Radius', max: 20, step: 0.05 }, { key: 'startAngle', label: 'Start Angle', step: 1, unit: '°' }, { key: 'endAngle', label: 'End Angle', step: 1, unit: '°' },
  ] },
  ellipse: { label: 'Ellipse', closed: true, smoothness: 1, fields: [{ key: 'radiusX', label: 'Radius X', max: 20, step: 0.05 }, { key: 'radiusZ', label: 'Radius Z', max: 20, step: 0.05 }] },
  rectangle: { label: 'Rectangle', closed: true, smoothness: 0, fields: [{ key: 'width', label: 'Width', max: 40, step: 0.05 }, { key: 'depth', label: 'Depth', max: 40, step: 0.05 }] },
  helix: { label: 'Helix', closed: false, smoothness: 1, fields: [
    { key: 'radius', label: 'Radius', max: 20, step: 0.05 }, { key: 'height', label: 'Height', max: 40, step: 0.05 }, { key: 'turns', label: 'Turns', max: 20, step: 0.1 },
  ] },
  line: { label: 'Line', closed: false, smoothness: 0, fields: [{ key: 'length', label: 'Length', max: 40, step: 0.05 }] },
  bounce: { label: 'Bounce', closed: false, smoothness: 1, fields: [
    { key: 'bounces', label: 'Bounces', max: 20, step: 1 }, { key: 'height', label: 'Height', max: 20, step: 0.05 },
    { key: 'keep', label: 'Height Kept', step: 0.05 }, { key: 'length', label: 'Length', max: 40, step: 0.05 },
  ] },
};

/** Vertices of a round shape (circle, ellipse): enough that a smooth path through them is round. */
export const ROUND_VERTICES = 16;
/** Vertices per turn of a helix, and per 360° of an arc. */
export const VERTICES_PER_TURN = 16;

const TAU = Math.PI * 2;
const DEG = Math.PI / 180;

/** Counter-clockwise seen from above (+Y): angle 0 on +X, 90° on −Z. */
const onCircle = (rx: number, rz: number, theta: number, y = 0): Vec3 => [rx * Math.cos(theta), y, -rz * Math.sin(theta)];

/** The shape's vertices in its own frame, before its rotation and position. */
export function localShapePoints(shape: PathShape): Vec3[] {
  switch (shape.kind) {
    case 'circle':
      return Array.from({ length: ROUND_VERTICES }, (_, i) => onCircle(shape.radius, shape.radius, (TAU * i) / ROUND_VERTICES));
    case 'ellipse':
      return Array.from({ length: ROUND_VERTICES }, (_, i) => onCircle(shape.radiusX, shape.radiusZ, (TAU * i) / ROUND_VERTICES));
    case 'polygon':
      return Array.from({ length: shape.sides }, (_, i) => onCircle(shape.radius, shape.radius, (TAU * i) / shape.sides));
    case 'star':
      // Tips on the radius, notches on the inner radius, alternating.
      return Array.from({ length: 2 * shape.points }, (_, i) => {
        const r = i % 2 === 0 ? shape.radius : shape.innerRadius;
        return onCircle(r, r, (Math.PI * i) / shape.points);
      });
    case 'arc': {
      const sweep = shape.endAngle - shape.startAngle;
      const segments = Math.max(2, Math.ceil((Math.abs(sweep) / 360) * VERTICES_PER_TURN));
      return Array.from({ length: segments + 1 }, (_, i) => onCircle(shape.radius, shape.radius, (shape.startAngle + (sweep * i) / segments) * DEG));
    }
    case 'rectangle': {
      const x = shape.width / 2, z = shape.depth / 2;
      return [[x, 0, z], [x, 0, -z], [-x, 0, -z], [-x, 0, z]];
    }
    case 'helix': {
      const segments = Math.max(2, Math.ceil(shape.turns * VERTICES_PER_TURN));
      return Array.from({ length: segments + 1 }, (_, i) => {
        const s = i / segments;
        return onCircle(shape.radius, shape.radius, TAU * shape.turns * s, shape.height * s);
      });
    }
    case 'line':
      return [[-shape.length / 2, 0, 0], [shape.length / 2, 0, 0]];
    case 'bounce':
      return bouncePoints(shape);
  }
}

export type BounceShape = Extract<PathShape, { kind: 'bounce' }>;

/** The height of each hop of a bounce: the first, then each keeping its share of the one before. */
export function hopHeights(shape: BounceShape): number[] {
  return Array.from({ length: shape.bounces }, (_, i) => shape.height * shape.keep ** i);
}

/**
 * A bounce from where it stands along +X: a contact, each hop's top, the next contact. A thrown
 * ball's horizontal speed is constant and a hop of height h lasts 2√(2h/g), so each hop is as
 * wide as √h is of the sum; its top is halfway. The contacts are the path's corners.
 */
function bouncePoints(shape: BounceShape): Vec3[] {
  const heights = hopHeights(shape);
  const total = heights.reduce((sum, h) => sum + Math.sqrt(h), 0);
  const points: Vec3[] = [[0, 0, 0]];
  let x = 0;
  for (const h of heights) {
    const width = (shape.length * Math.sqrt(h)) / total;
    points.push([x + width / 2, h, 0], [(x += width), 0, 0]);
  }
  return points;
}

/** The vertices of a shape that are corners (a bounce's contacts); none for the others. */
export function shapeCorners(shape: PathShape): number[] {
  return shape.kind === 'bounce' ? Array.from({ length: shape.bounces + 1 }, (_, i) => 2 * i) : [];
}

const clampCoordinate = (v: number) => Math.min(MAX_COORDINATE, Math.max(-MAX_COORDINATE, v));

/** The shape's vertices in the scene: turned by its rotation, then moved to its position. */
export function shapePoints(shape: PathShape): Vec3[] {
  const euler = new Euler(shape.rotation[0] * DEG, shape.rotation[1] * DEG, shape.rotation[2] * DEG, 'XYZ');
  const v = new Vector3();
  return localShapePoints(shape).map(([x, y, z]) => {
    v.set(x, y, z).applyEuler(euler);
    return [clampCoordinate(v.x + shape.position[0]), clampCoordinate(v.y + shape.position[1]), clampCoordinate(v.z + shape.position[2])];
  });
}

/** A new shape of `kind` with its default parameters. */
export function defaultShape(kind: ShapeKind): PathShape {
  return shapeSchema.parse({ kind });
}
