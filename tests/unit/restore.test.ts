// The one restore path for untrusted documents (io/restore.ts): it never throws, repairs what it
// safely can (with a warning) and otherwise names what is wrong by JSON path.
import { describe, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import { serializeScene } from '../../src/io/files';
import { MAX_DOCUMENT_BYTES, parseScene, type ParseResult } from '../../src/io/restore';
import { evaluate } from '../../src/engine/evaluate';
import { presetGraph } from '../../src/engine/cluster';
import { clipInactiveReason } from '../../src/engine/requirements';
import demoScene from '../../src/io/demo-scene.json';
import { DEMO_SCENES, type DemoName } from '../../src/io/demo';
import { linearClip, object, rawScene, track, type Raw } from './helpers/scene';
import { integer, mulberry32, pick, uniform, type Random } from './helpers/random';

function errorsOf(input: unknown): string[] {
  const result = parseScene(input);
  if (result.ok) throw new Error('expected the document to be rejected');
  return result.errors;
}

function accepted(input: unknown): Extract<ParseResult, { ok: true }> {
  const result = parseScene(input);
  if (!result.ok) throw new Error(`expected the document to be accepted:\n${result.errors.join('\n')}`);
  return result;
}

/** A valid one-object scene with one bend track; `edit` changes the raw document in place. */
function withBend(edit: (doc: Raw & { tracks: Raw[] }) => void = () => {}) {
  const doc = rawScene({ objects: [object('a')], tracks: [track('t', 'bend', 'a', [linearClip('c', 0, 1, { bendFactor: 1 })])] }) as Raw & { tracks: Raw[] };
  edit(doc);
  return doc;
}
/** Every message starts with a JSON path (or `(document)`), then a colon. */
const pathPrefix = /^(\(document\)|[A-Za-z_]\w*(\[\d+\]|\.[A-Za-z_]\w*)*|… and \d+ more problems)(: |$)/;

const clip0 = (doc: { tracks: Raw[] }) => (doc.tracks[0]!.clips as Raw[])[0]!;

describe('the demo scenes', () => {
  it.each(Object.keys(DEMO_SCENES))('the bundled %s demo parses with no warnings', (name) => {
    expect(accepted(DEMO_SCENES[name as DemoName].source).warnings).toEqual([]);
  });

  it('parses with no errors and no warnings', () => {
    const result = accepted(demoScene);
    expect(result.warnings).toEqual([]);
    expect(result.doc.objects.map((o) => o.id)).toEqual(['floor', 'ball', 'fish']);
    expect(result.doc.tracks.map((t) => t.stylization)).toEqual(['motionPath', 'squashStretch', 'motionPath', 'bend', 'arc']);
  });

  it('parses from its JSON text the same as from the object', () => {
    expect(accepted(JSON.stringify(demoScene)).doc).toEqual(accepted(demoScene).doc);
  });
});

describe('inputs that are not a scene at all', () => {
  it('rejects text that is not JSON', () => {
    expect(errorsOf('not json {')).toEqual([expect.stringMatching(/^\(document\): is not valid JSON/)]);
  });

  it.each([
    ['a number', 42, '(document): expected an object, got 42'],
    ['null', null, '(document): expected an object, got null'],
    ['an array', [1, 2], '(document): expected an object, got a list of 2'],
    ['JSON text of a number', '7', '(document): expected an object, got 7'],
    ['undefined', undefined, '(document): expected an object, got nothing'],
  ])('rejects %s', (_, input, message) => {
    expect(errorsOf(input)).toEqual([message]);
  });

  it('rejects a wrong or missing format tag', () => {
    expect(errorsOf({ ...rawScene(), format: 'excalidraw' })).toEqual(['format: expected "sway-scene", got "excalidraw" (is this a Sway scene?)']);
    expect(errorsOf({ version: 1, objects: [] })).toEqual(['format: expected "sway-scene", got nothing (is this a Sway scene?)']);
  });

  it.each([
    [0, 'version: expected a whole number from 1 to 2, got 0'],
    ['1', 'version: expected a whole number from 1 to 2, got "1"'],
    [1.5, 'version: expected a whole number from 1 to 2, got 1.5'],
    [undefined, 'version: expected a whole number from 1 to 2, got nothing'],
    [3, 'version: this document is version 3, made by a newer Sway; this one reads up to version 2'],
  ])('rejects version %j', (version, message) => {
    expect(errorsOf({ ...rawScene(), version })).toEqual([message]);
  });

  it('rejects text longer than the size limit before parsing it', () => {
    const huge = `{"format":"sway-scene","version":1,"name":"${'x'.repeat(MAX_DOCUMENT_BYTES)}","objects":[]}`;
    expect(errorsOf(huge)).toEqual(['(document): is 8.0 MB, more than the 8 MB a scene may be']);
  });
});

describe('an element that cannot be repaired is dropped, with a warning naming it and why', () => {
  /** The warnings of an accepted document. */
  const warningsOf = (input: unknown) => accepted(input).warnings;

  it.each([
    ['NaN', NaN, 'objects[0].position[1]: expected a number, got NaN; dropped object "a"'],
    ['Infinity', Infinity, 'objects[0].position[1]: expected a number, got Infinity; dropped object "a"'],
    ['-Infinity', -Infinity, 'objects[0].position[1]: expected a number, got -Infinity; dropped object "a"'],
    ['text', '2', 'objects[0].position[1]: expected a number, got "2"; dropped object "a"'],
  ])('an object with %s in a number field, while the rest of the scene loads', (_, value, message) => {
    const { doc, warnings } = accepted(rawScene({ objects: [object('a', 'duck', { position: [0, value, 0] }), object('b')] }));
    expect(warnings).toEqual([message]);
    expect(doc.objects.map((o) => o.id)).toEqual(['b']);
  });

  it('names the path and what was expected for wrong types', () => {
    expect(warningsOf(rawScene({ objects: [object('a', 'duck', { name: 5 })] }))).toEqual(['objects[0].name: expected text, got 5; dropped object "a"']);
    expect(warningsOf(rawScene({ objects: [object('a', 'teapot')] }))).toEqual([expect.stringMatching(/^objects\[0\]\.model: expected "ball" or "duck" or "fish" or "floor" or .* or "custom", got "teapot"; dropped object "a"$/)]);
    expect(warningsOf(rawScene({ objects: [object('a', 'duck', { color: 'red' })] }))).toEqual([expect.stringMatching(/^objects\[0\]\.color: .*"#ff8800".*got "red"; dropped object "a"$/)]);
    expect(warningsOf(rawScene({ objects: [object('a', 'duck', { color: 'red', name: 5 })] }))).toEqual([expect.stringMatching(/^objects\[0\]\.name: .* \(and 1 more problem\); dropped object "a"$/)]);
  });

  it('a track with a wrong field is dropped, and a track of a dropped object with it', () => {
    const { doc, warnings } = accepted(withBend((d) => { d.tracks[0]!.muted = 'yes'; }));
    expect(doc.tracks).toEqual([]);
    expect(warnings).toEqual(['tracks[0].muted: expected true or false, got "yes"; dropped track "t"']);
    const orphan = accepted(withBend((d) => { (d.objects as Raw[])[0]!.model = 'teapot'; }));
    expect(orphan.doc.tracks).toEqual([]);
    expect(orphan.warnings[1]).toBe('tracks[0].target.id: no object "a" in this scene; dropped track "t"');
  });

  it('a clip with a negative duration is dropped, the rest of its track stays', () => {
    const raw = withBend((d) => { d.tracks[0]!.clips = [linearClip('bad', 0, -3, {}), linearClip('good', 2, 1, {})]; });
    const { doc, warnings } = accepted(raw);
    expect(warnings).toEqual(['tracks[0].clips[0].duration: expected a number ≥ 0.001, got -3; dropped clip "bad"']);
    expect(doc.tracks[0]!.clips.map((c) => c.id)).toEqual(['good']);
  });

  it('a clip of a degenerate length (1e-320 s) is dropped by name, and nothing turns NaN', () => {
    const raw = withBend((d) => { d.tracks[0]!.clips = [linearClip('tiny', 0, 1e-320, {}), linearClip('good', 2, 1, {})]; });
    const { doc, warnings } = accepted(raw);
    expect(warnings).toEqual(['tracks[0].clips[0].duration: expected a number ≥ 0.001, got 1e-320; dropped clip "tiny"']);
    expect(doc.tracks[0]!.clips.map((c) => c.id)).toEqual(['good']);
    for (const t of [0, 1e-320, 2.5]) for (const pose of evaluate(doc, t)) expect([...pose.lattice, ...pose.position.toArray()].every(Number.isFinite)).toBe(true);
  });

  it('quotes only the start of text over a field’s length limit', () => {
    const [message] = warningsOf(rawScene({ objects: [object('a', 'duck', { name: 'n'.repeat(121) })] }));
    expect(message).toBe(`objects[0].name: expected at most 120 characters, got "${'n'.repeat(40)}…"; dropped object "a"`);
  });

  it('a wrong type in a clip parameter is not clamped: the clip is dropped', () => {
    expect(warningsOf(withBend((d) => { (clip0(d).params as Raw).bendFactor = 'lots'; }))).toEqual([
      'tracks[0].clips[0].params.bendFactor: expected a number, got "lots"; dropped clip "c"',
    ]);
  });

  it('a track with a stylization this Sway does not know is dropped, by name', () => {
    const { doc, warnings } = accepted(withBend((d) => { d.tracks.push(track('w', 'wobble', 'a', [linearClip('w1', 0, 1, {})])); }));
    expect(doc.tracks.map((t) => t.id)).toEqual(['t']);
    expect(warnings).toEqual([expect.stringMatching(/^tracks\[1\]\.stylization: no stylization "wobble" in this version of Sway \(it knows motionPath, .*\); dropped track "w"$/)]);
  });

  it('a graph node naming an unknown Action is dropped with its edges; the track stays, its cluster incomplete and its clips inactive', () => {
    const raw = withBend((d) => {
      const graph = presetGraph('bend', 'g') as unknown as { nodes: Raw[] };
      graph.nodes[1]!.action = 'explode';
      d.graphs = [graph];
      d.tracks[0]!.graphId = 'g';
    });
    const { doc, warnings } = accepted(raw);
    expect(doc.graphs[0]!.nodes.map((n) => n.kind)).toEqual(['animation', 'effect']);
    expect(doc.graphs[0]!.edges).toEqual([]);
    expect(warnings[0]).toMatch(/^graphs\[0\]\.nodes\[1\]\.action: expected .*"bend".*, got "explode"; dropped node "g-action"$/);
    expect(warnings.slice(1)).toEqual([
      'graphs[0].edges[0]: it connects a node that is not in this graph; dropped edge "g-e1"',
      'graphs[0].edges[1]: it connects a node that is not in this graph; dropped edge "g-e2"',
    ]);
    expect(doc.tracks[0]!.clips[0]!.params).toEqual({ bendFactor: 1 });
    expect(clipInactiveReason(doc, doc.tracks[0]!, doc.tracks[0]!.clips[0]!)).toBe("Its node graph's cluster is incomplete: no Action node is connected to the Effect node.");
  });

  it('drops an edge between handles of different types, or a second edge into one input', () => {
    const raw = withBend((d) => {
      const graph = presetGraph('bend', 'g') as unknown as { nodes: Raw[]; edges: Raw[] };
      graph.nodes.push({ id: 'spare', kind: 'action', position: { x: 0, y: 0 }, action: 'rotate' });
      graph.edges.push({ id: 'typed', source: 'g-animation', target: 'g-effect', sourceHandle: 'progress', targetHandle: 'action' });
      graph.edges.push({ id: 'second', source: 'spare', target: 'g-effect', sourceHandle: 'action', targetHandle: 'action' });
      d.graphs = [graph];
      d.tracks[0]!.graphId = 'g';
    });
    const { doc, warnings } = accepted(raw);
    expect(warnings).toEqual([
      'graphs[0].edges[2]: a progress output connects only to a progress input; dropped edge "typed"',
      'graphs[0].edges[3]: that input is already connected; dropped edge "second"',
    ]);
    expect(doc.graphs[0]!.edges.map((e) => e.id)).toEqual(['g-e1', 'g-e2']);
  });

  it('bad settings and name fall back to the defaults', () => {
    const { doc, warnings } = accepted(withBend((d) => { d.settings = { fps: 0, duration: 6 }; d.name = 7; }));
    expect(doc.settings).toEqual({ fps: 30, duration: 6 });
    expect(doc.name).toBe('Untitled');
    expect(warnings).toEqual(['name: expected text, got 7; using "Untitled"', 'settings.fps: expected a number ≥ 1, got 0; using 30']);
  });
});

describe('input that is not a Sway scene, or breaks a hard limit, is refused whole', () => {
  it('lists at most 50 problems and says how many more there are', () => {
    const paths = Array.from({ length: 60 }, (_, i) => ({ id: `p${i}`, name: 'p', points: Array.from({ length: 2001 }, () => [0, 0, 0]) }));
    const errors = errorsOf(rawScene({ paths }));
    expect(errors).toHaveLength(51);
    expect(errors[0]).toMatch(/^paths\[0\]\.points: expected at most 2000 items/);
    expect(errors[50]).toBe('… and 10 more problems');
  });

  it('refuses a top-level list of the wrong type', () => {
    expect(errorsOf(rawScene({ objects: {} }))).toEqual(['objects: expected a list, got an object']);
  });
});

describe('oversized lists', () => {
  it('rejects 100000 objects, naming `objects`, without walking them', () => {
    // Each element is invalid too: walking them would report (and spend time on) 200000 more problems.
    const objects = Array.from({ length: 100_000 }, (_, i) => ({ id: `o${i}` }));
    // One error, for the list: its elements were not read.
    expect(errorsOf(rawScene({ objects }))).toEqual(['objects: expected at most 500 items, got 100000']);
  });

  it('rejects oversized nested lists by path', () => {
    const points = Array.from({ length: 2001 }, (_, i) => [i, 0, 0]);
    expect(errorsOf(rawScene({ paths: [{ id: 'p', name: 'p', points }] }))).toEqual(['paths[0].points: expected at most 2000 items, got 2001']);
    const clips = Array.from({ length: 2001 }, (_, i) => linearClip(`c${i}`, i, 1, {}));
    expect(errorsOf(withBend((d) => { d.tracks[0]!.clips = clips; }))).toEqual(['tracks[0].clips: expected at most 2000 items, got 2001']);
  });
});

describe('repairs, each with a warning', () => {
  it('drops unknown fields', () => {
    const raw = withBend((d) => {
      d.extra = 1;
      (d.objects as Raw[])[0]!.wings = 2;
      d.tracks[0]!.colour = 'blue';
      (clip0(d).params as Raw).bogus = true;
    });
    const { doc } = accepted(raw);
    expect(doc).not.toHaveProperty('extra');
    expect(doc.objects[0]).not.toHaveProperty('wings');
    expect(doc.tracks[0]).not.toHaveProperty('colour');
    expect(doc.tracks[0]!.clips[0]!.params).not.toHaveProperty('bogus');
  });

  it('renames duplicate ids and keeps references on the first holder', () => {
    const raw = withBend((d) => {
      d.objects = [object('a', 'duck'), object('a', 'fish'), object('a-2', 'ball')];
      d.groups = [{ id: 'a', name: 'g', members: ['a'] }]; // objects and groups share a namespace
    });
    const { doc, warnings } = accepted(raw);
    expect(doc.objects.map((o) => [o.id, o.model])).toEqual([['a', 'duck'], ['a-2', 'fish'], ['a-2-2', 'ball']]);
    expect(doc.groups[0]!.id).toBe('a-3');
    expect(warnings).toEqual([
      'objects[1].id: "a" was used twice; renamed to "a-2"',
      'objects[2].id: "a-2" was used twice; renamed to "a-2-2"',
      'groups[0].id: "a" was used twice; renamed to "a-3"',
    ]);
    expect(doc.tracks[0]!.target.id).toBe('a');
  });

  it('clamps out-of-range clip parameters to their limits', () => {
    const { doc, warnings } = accepted(withBend((d) => { (clip0(d).params as Raw).bendFactor = 50; }));
    expect(doc.tracks[0]!.clips[0]!.params).toMatchObject({ bendFactor: 10 });
    expect(warnings).toEqual(['tracks[0].clips[0].params.bendFactor: expected a number ≤ 10, got 50; set to 10']);
  });

  it('clamps each element of a tuple parameter', () => {
    const raw = rawScene({ objects: [object('a')], tracks: [track('t', 'scale', 'a', [linearClip('c', 0, 1, { endScale: [0, 1, 200] })])] });
    const { doc, warnings } = accepted(raw);
    expect(doc.tracks[0]!.clips[0]!.params).toMatchObject({ endScale: [0.01, 1, 100] });
    expect(warnings).toHaveLength(2);
    expect(warnings[0]).toMatch(/^tracks\[0\]\.clips\[0\]\.params\.endScale\[0\]: .*got 0; set to 0\.01$/);
    expect(warnings[1]).toMatch(/^tracks\[0\]\.clips\[0\]\.params\.endScale\[2\]: .*got 200; set to 100$/);
  });

  it('removes group members that name no object', () => {
    const { doc, warnings } = accepted(rawScene({ objects: [object('a')], groups: [{ id: 'g', name: 'g', members: ['a', 'ghost', 'a'] }] }));
    expect(doc.groups[0]!.members).toEqual(['a']);
    expect(warnings).toEqual(['groups[0].members[1]: no object "ghost"; removed from the group']);
  });

});

describe('references and timing', () => {
  const dropped = (input: unknown) => accepted(input);

  it('drops a track targeting a missing object or group', () => {
    expect(dropped(withBend((d) => { d.tracks[0]!.target = { kind: 'object', id: 'ghost' }; })).warnings).toEqual(['tracks[0].target.id: no object "ghost" in this scene; dropped track "t"']);
    expect(dropped(withBend((d) => { d.tracks[0]!.target = { kind: 'group', id: 'a' }; })).warnings).toEqual(['tracks[0].target.id: no group "a" in this scene; dropped track "t"']);
  });

  it('drops a motion path clip naming a missing path', () => {
    const raw = rawScene({ objects: [object('a')], tracks: [track('t', 'motionPath', 'a', [linearClip('c', 0, 1, { pathId: 'nowhere' })])] });
    const { doc, warnings } = dropped(raw);
    expect(warnings).toEqual(['tracks[0].clips[0].params.pathId: no motion path "nowhere" in this scene; dropped clip "c"']);
    expect(doc.tracks[0]!.clips).toEqual([]);
  });

  it('names the missing path by the clip’s index in the document, even when clips are out of order', () => {
    const raw = rawScene({
      objects: [object('a')],
      paths: [{ id: 'p', name: 'p', points: [[0, 0, 0], [1, 0, 0]] }],
      tracks: [track('t', 'motionPath', 'a', [linearClip('late', 5, 1, { pathId: 'p' }), linearClip('early', 0, 1, { pathId: 'nowhere' })])],
    });
    const { doc, warnings } = dropped(raw);
    expect(warnings).toEqual(['tracks[0].clips[1].params.pathId: no motion path "nowhere" in this scene; dropped clip "early"']);
    expect(doc.tracks[0]!.clips.map((c) => c.id)).toEqual(['late']);
  });

  it('reports a motion path clip without a path once', () => {
    const raw = rawScene({ objects: [object('a')], tracks: [track('t', 'motionPath', 'a', [linearClip('c', 0, 1, {})])] });
    expect(dropped(raw).warnings).toEqual(['tracks[0].clips[0].params.pathId: expected text, got nothing; dropped clip "c"']);
  });

  it('drops the later of two overlapping clips on one track, and accepts touching ones in any order', () => {
    const overlapping = withBend((d) => { d.tracks[0]!.clips = [linearClip('x', 0, 1, {}), linearClip('y', 0.5, 1, {})]; });
    const { doc, warnings } = dropped(overlapping);
    expect(warnings).toEqual(['tracks[0].clips: clip "y" starts at 0.5s, inside clip "x" (0s–1s); clips of one track may not overlap, so it was dropped']);
    expect(doc.tracks[0]!.clips.map((c) => c.id)).toEqual(['x']);
    const touching = withBend((d) => { d.tracks[0]!.clips = [linearClip('y', 1, 1, {}), linearClip('x', 0, 1, {})]; });
    expect(accepted(touching).doc.tracks[0]!.clips.map((c) => c.id)).toEqual(['x', 'y']);
  });

  it('drops a track whose graph is missing or runs another stylization, and keeps one whose cluster is incomplete', () => {
    expect(dropped(withBend((d) => { d.tracks[0]!.graphId = 'nope'; })).warnings).toEqual(['tracks[0].graphId: no graph "nope" in this scene; dropped track "t"']);
    const wrongKind = withBend((d) => { d.graphs = [presetGraph('scale', 'g')]; d.tracks[0]!.graphId = 'g'; });
    expect(dropped(wrongKind).warnings).toEqual(['tracks[0].graphId: graph "g" runs scale, but the track is bend; dropped track "t"']);
    const unwired = withBend((d) => { d.graphs = [{ ...presetGraph('bend', 'g'), edges: [] }]; d.tracks[0]!.graphId = 'g'; });
    const incomplete = accepted(unwired);
    expect(incomplete.warnings).toEqual([]);
    expect(incomplete.doc.tracks[0]!.clips.map((c) => c.id)).toEqual(['c']);
    const wired = withBend((d) => { d.graphs = [presetGraph('bend', 'g')]; d.tracks[0]!.graphId = 'g'; });
    expect(accepted(wired).doc.tracks[0]!.graphId).toBe('g');
  });
});

describe('clip parameters are keyed by the Action the cluster runs', () => {
  it('a bend track whose graph swaps Bend for Rotate keeps its clips and their timing, with Rotate’s parameters', () => {
    const raw = withBend((d) => {
      const graph = presetGraph('bend', 'g') as unknown as { nodes: Raw[] };
      graph.nodes[1]!.action = 'rotate';
      d.graphs = [graph];
      d.tracks[0]!.graphId = 'g';
      d.tracks[0]!.clips = [linearClip('c', 0.5, 2, { bendFactor: 1, endRotation: [0, 90, 0] })];
    });
    const { doc } = accepted(raw);
    const clip = doc.tracks[0]!.clips[0]!;
    expect([clip.start, clip.duration]).toEqual([0.5, 2]);
    // Validated as Rotate: its defaults filled in, Bend's parameter left behind.
    expect(clip.params).toEqual({ startRotation: [0, 0, 0], endRotation: [0, 90, 0] });
    const q = evaluate(doc, 2.5)[0]!.quaternion;
    expect((2 * Math.atan2(q.y, q.w) * 180) / Math.PI).toBeCloseTo(90, 6);
  });

  it('an out-of-range Rotate parameter on that swapped track is clamped by Rotate’s range', () => {
    const raw = withBend((d) => {
      const graph = presetGraph('bend', 'g') as unknown as { nodes: Raw[] };
      graph.nodes[1]!.action = 'rotate';
      d.graphs = [graph];
      d.tracks[0]!.graphId = 'g';
      d.tracks[0]!.clips = [linearClip('c', 0, 1, { endRotation: [0, 9000, 0] })];
    });
    expect(accepted(raw).warnings).toEqual(['tracks[0].clips[0].params.endRotation[1]: expected a number ≤ 3600, got 9000; set to 3600']);
  });
});

describe('a saved version-1 file (tests/unit/fixtures/version-1-saved.sway.json)', () => {
  it('loads as it was saved, with no warnings (parameters added since get their defaults)', () => {
    const text = readFileSync(new URL('./fixtures/version-1-saved.sway.json', import.meta.url), 'utf8');
    const { doc, warnings } = accepted(text);
    expect(warnings).toEqual([]);
    // Migrated to version 2: the edges name their handles, and the track running a Custom Effect node is a Custom track.
    const saved = JSON.parse(text);
    saved.version = 2;
    saved.tracks.find((t: Raw) => t.graphId === 'fish-spin-graph').stylization = 'custom';
    expect(doc).toMatchObject(saved);
    expect(doc.graphs[0]!.edges.map((e) => [e.sourceHandle, e.targetHandle])).toEqual([['progress', 'progress'], ['action', 'action']]);
    expect(doc.tracks.find((t) => t.stylization === 'scale')!.clips[0]!.params.preserveVolume).toBe('off');
    expect(doc.objects.every((o) => o.hidden === false)).toBe(true); // `hidden` came later, with a default
  });
});

describe('documents restore accepts can be evaluated', () => {
  /** Accepted documents must evaluate to finite poses; rejecting them is fine too. */
  function expectRejectedOrFinite(raw: Raw): void {
    const result = parseScene(raw);
    if (!result.ok) {
      expect(result.errors[0]).toMatch(pathPrefix);
      return;
    }
    for (const t of [0, 0.5, 1]) {
      for (const pose of evaluate(result.doc, t)) {
        expect([...pose.position.toArray(), ...pose.quaternion.toArray(), ...pose.lattice].every(Number.isFinite)).toBe(true);
      }
    }
  }

  it('a motion path with a huge but finite coordinate (1e308)', () => {
    expectRejectedOrFinite(rawScene({
      objects: [object('a')],
      paths: [{ id: 'p', name: 'p', points: [[0, 0, 0], [1, 1e308, 0], [2, 0, 0]] }],
      tracks: [track('t', 'motionPath', 'a', [linearClip('c', 0, 1, { pathId: 'p' })])],
    }));
  });

  it('a freeform Bend Center with a huge but finite coordinate (1e308)', () => {
    expectRejectedOrFinite(rawScene({
      objects: [object('a')],
      tracks: [track('t', 'bend', 'a', [linearClip('c', 0, 1, { bendCenter: 'freeform', bendCenterPoint: [1e308, 0, 0], bendDirection: '+Y', bendFactor: 10 })])],
    }));
  });
});

// ─── Fuzz ─────────────────────────────────────────────────────────────────────────────────────

const KEYS = ['format', 'version', 'objects', 'tracks', 'paths', 'groups', 'graphs', 'id', 'name', 'model', 'clips', 'params', 'start', 'duration', 'target', 'kind', 'points', 'nodes', 'edges', 'curve', '__proto__', 'constructor'];
const ATOMS: unknown[] = [0, -0, 1, -3, 0.5, 1e308, -1e308, NaN, Infinity, -Infinity, '', 'a', 'sway-scene', 'duck', 'bend', 'motionPath', 'object', 'group', true, false, null, undefined];

function randomValue(random: Random, depth: number): unknown {
  const roll = random();
  if (depth <= 0 || roll < 0.45) return random() < 0.3 ? uniform(random, -1e3, 1e3) : pick(random, ATOMS);
  if (roll < 0.7) return Array.from({ length: integer(random, 0, 4) }, () => randomValue(random, depth - 1));
  const out: Record<string, unknown> = {};
  for (let n = integer(random, 0, 5); n > 0; n--) out[pick(random, KEYS)] = randomValue(random, depth - 1);
  return out;
}

/** Every string in the demo, so a mutation can swap one id for another (a plausible mistake). */
const DEMO_STRINGS = JSON.stringify(demoScene).match(/"[^"]*"/g)!.map((s) => JSON.parse(s) as string);

/** A plausible edit of a leaf: nearby or edge numbers, other ids and names, or any random value. */
function mutateLeaf(random: Random, leaf: unknown): unknown {
  const roll = random();
  if (typeof leaf === 'number' && roll < 0.6) return random() < 0.5 ? leaf + uniform(random, -3, 3) : pick(random, [0, -1, 1e-12, 11, 100, 4000]);
  if (typeof leaf === 'string' && roll < 0.6) return pick(random, DEMO_STRINGS);
  return randomValue(random, 2);
}

/** Edits, deletes or replaces one random node of a copy of `doc`. */
function mutate(random: Random, doc: unknown): unknown {
  const copy = structuredClone(doc) as Record<string, unknown>;
  let node: Record<string, unknown> = copy;
  for (let depth = 0; depth < 8; depth++) {
    const keys = Object.keys(node);
    if (keys.length === 0) break;
    const key = pick(random, keys);
    const child = node[key];
    if (child === null || typeof child !== 'object' || random() < 0.1) {
      if (random() < 0.15) delete node[key];
      else node[key] = mutateLeaf(random, child);
      return copy;
    }
    node = child as Record<string, unknown>;
  }
  return copy;
}

function expectWellFormed(result: ParseResult): void {
  if (result.ok) {
    expect(result.warnings.every((w) => pathPrefix.test(w))).toBe(true);
    return;
  }
  expect(result.errors.length).toBeGreaterThan(0);
  for (const error of result.errors) {
    expect(typeof error).toBe('string');
    expect(error, error).toMatch(pathPrefix);
    // The catch-all in parseScene means restore itself crashed on this input.
    expect(error, error).not.toMatch(/could not be read/);
  }
}

describe('fuzz', () => {
  for (const seed of [101, 202, 303]) {
    it(`never throws and always names a path for random JSON-ish values (seed ${seed})`, () => {
      const random = mulberry32(seed);
      for (let n = 0; n < 400; n++) {
        const value = randomValue(random, 4);
        const input = random() < 0.5 ? value : { format: 'sway-scene', version: 1, ...(typeof value === 'object' && value !== null && !Array.isArray(value) ? value : {}) };
        expectWellFormed(parseScene(input));
        expectWellFormed(parseScene(JSON.stringify(input) ?? 'undefined'));
      }
    });

    it(`mutated demo scenes are rejected cleanly, or restored to a document that round-trips and evaluates (seed ${seed})`, () => {
      const random = mulberry32(seed + 7);
      let acceptedCount = 0;
      for (let n = 0; n < 150; n++) {
        let raw: unknown = demoScene;
        for (let m = integer(random, 1, 2); m > 0; m--) raw = mutate(random, raw);
        const result = parseScene(raw);
        expectWellFormed(result);
        if (!result.ok) continue;
        acceptedCount++;
        // A restored document is a fixed point: restoring it again changes nothing and warns of nothing.
        const saved = JSON.parse(JSON.stringify(result.doc)); // as a file or link would carry it (-0 becomes 0)
        const again = accepted(saved);
        expect(again.warnings).toEqual([]);
        expect(again.doc).toEqual(saved);
        for (const t of [0, 1.7, 5]) {
          for (const pose of evaluate(result.doc, t)) {
            expect([...pose.position.toArray(), ...pose.quaternion.toArray(), ...pose.lattice].every(Number.isFinite)).toBe(true);
          }
        }
      }
      expect(acceptedCount).toBeGreaterThan(10); // the fuzz must reach the repair and evaluate paths
    }, 30_000);
  }
});

describe('hostile and huge documents', () => {
  /** A valid scene with `tracks` × `perTrack` clips on one duck; clip ids from `id`. */
  function manyClips(tracks: number, perTrack: number, id = (t: number, c: number) => `c${t}-${c}`): Raw {
    return rawScene({
      objects: [object('a')],
      tracks: Array.from({ length: tracks }, (_, t) => track(`t${t}`, 'bend', 'a', Array.from({ length: perTrack }, (_, c) => linearClip(id(t, c), c * 0.5, 0.4, { bendFactor: 0.3 })))),
    });
  }

  it('repairs 16,000 copies of one clip id in linear time, listing the first 1,000 repairs and counting the rest', () => {
    const { doc, warnings, repairs } = accepted(manyClips(8, 2000, () => 'c'));
    const ids = doc.tracks.flatMap((t) => t.clips.map((c) => c.id));
    expect(new Set(ids).size).toBe(16_000);
    expect(warnings).toHaveLength(1001);
    expect(warnings[1000]).toBe('… and 14999 more repairs');
    expect(repairs).toBe(15_999);
  });

  it('refuses more clips than the scene limit before reading any of them', () => {
    expect(errorsOf(manyClips(9, 2000, () => 'c'))).toEqual(['tracks: 18000 clips in all, more than the 16000 a scene may have']);
  });

  it('a scene at the clip limit, with the longest ids and full parameters, saves as text that Open accepts', () => {
    const doc = accepted(manyClips(8, 2000, (t, c) => `${'x'.repeat(52)}-${t}-${String(c).padStart(4, '0')}`)).doc;
    const text = serializeScene(doc);
    expect(new TextEncoder().encode(text).length).toBeLessThan(MAX_DOCUMENT_BYTES);
    expect(accepted(text).doc).toEqual(doc);
  });

  it('counts the size limit in bytes, not characters', () => {
    const euros = '€'.repeat(3 * 1024 * 1024); // 3 M characters, 9 MB of UTF-8
    expect(errorsOf(euros)).toEqual(['(document): is 9.0 MB, more than the 8 MB a scene may be']);
  });

  it('drops a clip that would end after the longest a scene may last', () => {
    const { doc, warnings } = accepted(withBend((d) => { d.tracks[0]!.clips = [linearClip('late', 3000, 1000, {})]; }));
    expect(doc.tracks[0]!.clips).toEqual([]);
    expect(warnings).toEqual(['tracks[0].clips[0].duration: the clip would end at 4000s, after the 3600s a scene may last; dropped clip "late"']);
  });

  it('takes control and text-direction characters out of names, with a warning', () => {
    const { doc, warnings } = accepted(rawScene({ name: 'Scene\u0007', objects: [object('a', 'duck', { name: 'gnp\u202Eexe.duck' })] }));
    expect(doc.objects[0]!.name).toBe('gnpexe.duck');
    expect(doc.name).toBe('Scene');
    expect(warnings).toEqual([
      'name: held 1 control or text-direction character; removed',
      'objects[0].name: held 1 control or text-direction character; removed',
    ]);
  });

  it('names an infinite version for what it is', () => {
    expect(errorsOf('{"format": "sway-scene", "version": 1e999, "objects": []}')).toEqual(['version: expected a whole number from 1 to 2, got Infinity']);
  });
});

describe('hostile documents: nesting, already-parsed objects and JSON errors', () => {
  const clipWithParams = (params: unknown) => rawScene({ objects: [object('a')], tracks: [track('t', 'bend', 'a', [linearClip('c', 0, 1, params as Raw)])] });
  const deepValue = (depth: number) => {
    let value: unknown = 1;
    for (let i = 0; i < depth; i++) value = { deeper: value };
    return value;
  };

  it('a 10,000-deep value inside clip parameters, as text, is dropped as an unknown key and costs nothing', () => {
    // Written as text by hand: JSON.stringify itself overflows the stack at this depth.
    const text = JSON.stringify(clipWithParams({ bendFactor: 0.5, junk: 'DEEP' })).replace('"DEEP"', `${'{"deeper":'.repeat(10_000)}1${'}'.repeat(10_000)}`);
    const { doc } = accepted(text);
    expect(doc.tracks[0]!.clips[0]!.params).toEqual(expect.objectContaining({ bendFactor: 0.5 }));
    expect(doc.tracks[0]!.clips[0]!.params).not.toHaveProperty('junk');
  });

  it('an already-parsed object nested 10,000 deep is refused by the path where it goes too deep', () => {
    const errors = errorsOf(clipWithParams({ bendFactor: 0.5, junk: deepValue(10_000) }));
    expect(errors).toHaveLength(1);
    expect(errors[0]).toMatch(/^tracks\[0\]\.clips\[0\]\.params\.junk(\.deeper)+: nested more than 64 levels deep/);
  });

  it('an already-parsed object that refers to itself is refused, not walked forever', () => {
    const doc = clipWithParams({ bendFactor: 0.5 }) as Raw;
    (doc as Record<string, unknown>).loop = doc;
    expect(errorsOf(doc)[0]).toMatch(/^loop(\.loop)*: nested more than 64 levels deep \(or refers to itself\)$/);
  });

  it('an already-parsed object is held to the same byte limit as text, counted in UTF-8', () => {
    const euros = '€'.repeat(3 * 1024 * 1024); // 3 M characters, 9 MB of UTF-8
    expect(errorsOf(rawScene({ objects: [], name: euros }))).toEqual(['(document): is more than the 8 MB a scene may be']);
  });

  it('says where a NaN is in the text, and that JSON has none', () => {
    const text = '{\n  "format": "sway-scene",\n  "version": 1,\n  "objects": [{ "id": "a", "position": [0, NaN, 0] }]\n}';
    expect(errorsOf(text)).toEqual(['(document): is not valid JSON: unexpected "NaN" at line 4, column 44 (JSON has no NaN or Infinity: write a number)']);
  });

  it('gives a line and column for other broken JSON too', () => {
    expect(errorsOf('{"format": "sway-scene",\n "objects": [1, 2,]}')).toEqual(['(document): is not valid JSON: a value was expected at line 2, column 19']);
    expect(errorsOf('{"format": "sway-scene"} trailing')).toEqual(['(document): is not valid JSON: unexpected "trailing" at line 1, column 26']);
  });
});
