// Motion paths in the viewport (paper §4.1, Figure 3a): every path as a line, the selected object's
// (and the selected clip's) highlighted with handles at its vertices, and the object's place on its
// path at the playhead. Drag a handle to move a vertex on the working plane, drag the line to move
// the whole path (Figure 2h), click the line to add a vertex there, shift-click to add one after the
// selected vertex, Delete to remove it, double-click a handle (or press C) to make its vertex a
// corner or smooth again; corners are drawn larger and darker. Each edit is one undo step; the marker moves per frame
// without rendering React.
import { useFrame, useThree, type ThreeEvent } from '@react-three/fiber';
import { useEffect, useMemo } from 'react';
import { BufferAttribute, BufferGeometry, Line, LineBasicMaterial, Points, PointsMaterial, Vector3, type Camera } from 'three';
import { bakedPathOf } from '../../engine/compile';
import { compiledSceneOf } from '../../engine/evaluate';
import { nearestSegment, samplePathAt } from '../../engine/path-sampling';
import type { MotionPath, SceneDoc, Vec3 } from '../../engine/schema';
import { findClip } from '../../store/edits';
import { deleteVertex, insertVertex, isCorner, moveVertex, pathsOfObject, setVertexCorner, translatePath } from '../../store/path-edits';
import { useScene } from '../../store/scene-store';
import { useUi } from '../../store/ui-store';
import { useSceneValue } from '../hooks/useSceneValue';
import { orbitControls } from './OrbitCamera';
import { pointerOnPlane } from './path-picking';

/** Pixels a press may travel and still be a click. */
const CLICK_SLOP_PX = 4;

// Green: apart from the scene's colours and the lattice's amber, so tests can find it on the canvas.
export const PATH_COLOUR = '#12b886';
const lineMaterial = new LineBasicMaterial({ color: PATH_COLOUR, depthTest: false, transparent: true });
const fadedMaterial = new LineBasicMaterial({ color: '#8a93a0', depthTest: false, transparent: true, opacity: 0.35 });
const handleMaterial = new PointsMaterial({ color: PATH_COLOUR, size: 10, sizeAttenuation: false, depthTest: false, transparent: true });
const cornerMaterial = new PointsMaterial({ color: '#0a5c45', size: 14, sizeAttenuation: false, depthTest: false, transparent: true });
const selectedMaterial = new PointsMaterial({ color: '#d01fd0', size: 14, sizeAttenuation: false, depthTest: false, transparent: true });
const markerMaterial = new PointsMaterial({ color: '#1d2433', size: 12, sizeAttenuation: false, depthTest: false, transparent: true });

/** The selected clip's path, if it is a Motion Path clip. */
function clipPathId(doc: SceneDoc, clipId: string | null): string | null {
  const found = clipId ? findClip(doc, clipId) : null;
  const pathId = found?.clip.params.pathId;
  return typeof pathId === 'string' && doc.paths.some((p) => p.id === pathId) ? pathId : null;
}

/** Where shift-click adds a vertex: after the selected vertex, else at the end of the selected clip's path. */
function insertionPoint(doc: SceneDoc): { pathId: string; after: number } | null {
  const { selectedVertex, selectedClipIds } = useUi.getState();
  const vertexPath = selectedVertex && doc.paths.find((p) => p.id === selectedVertex.pathId);
  if (vertexPath && selectedVertex.index < vertexPath.points.length) return { pathId: vertexPath.id, after: selectedVertex.index };
  const pathId = clipPathId(doc, selectedClipIds[0] ?? null);
  const path = pathId ? doc.paths.find((p) => p.id === pathId) : undefined;
  return path ? { pathId: path.id, after: path.points.length - 1 } : null;
}

const isTextEntry = (target: EventTarget | null) =>
  target instanceof HTMLElement && (target.isContentEditable || ['INPUT', 'TEXTAREA', 'SELECT'].includes(target.tagName));

interface DragContext {
  camera: Camera;
  element: HTMLElement;
}

/**
 * A drag on the working plane through `anchor`: previews `edit(doc, delta)` as a gesture (one undo
 * step on release). A press that does not travel is a click, and runs `onClick` instead.
 */
function dragOnPlane(native: PointerEvent, context: DragContext, anchor: Vec3, label: string, edit: (doc: SceneDoc, delta: Vec3) => SceneDoc, onClick?: () => void): void {
  const plane = useUi.getState().workingPlane;
  const { camera, element } = context;
  const start = pointerOnPlane(native.clientX, native.clientY, element, camera, plane, anchor) ?? anchor;
  const orbit = orbitControls.current;
  if (orbit) orbit.enabled = false;
  const store = useScene.getState();
  store.beginGesture(label);
  let moved = false;
  const onMove = (event: PointerEvent) => {
    if (!moved && Math.hypot(event.clientX - native.clientX, event.clientY - native.clientY) < CLICK_SLOP_PX) return;
    moved = true;
    const at = pointerOnPlane(event.clientX, event.clientY, element, camera, plane, anchor);
    if (at) useScene.getState().preview((doc) => edit(doc, [at[0] - start[0], at[1] - start[1], at[2] - start[2]]));
  };
  const onUp = () => {
    window.removeEventListener('pointermove', onMove);
    window.removeEventListener('pointerup', onUp);
    window.removeEventListener('pointercancel', onUp);
    if (orbit) orbit.enabled = true;
    swallowNextClick();
    if (moved) useScene.getState().commitGesture();
    else {
      useScene.getState().cancelGesture();
      onClick?.();
    }
  };
  window.addEventListener('pointermove', onMove);
  window.addEventListener('pointerup', onUp);
  window.addEventListener('pointercancel', onUp);
}

const stop = (event: ThreeEvent<MouseEvent>) => event.stopPropagation();

/**
 * The click that ends a press the path took is the path's: objects in front of the line and the
 * empty-space deselect must not see it.
 */
function swallowNextClick(): void {
  const until = performance.now() + 500;
  const onClick = (event: MouseEvent) => {
    window.removeEventListener('click', onClick, true);
    if (performance.now() < until) event.stopPropagation();
  };
  window.addEventListener('click', onClick, true);
}

function PathView({ path, highlighted, selectedIndex, context }: { path: MotionPath; highlighted: boolean; selectedIndex: number | null; context: DragContext }) {
  const baked = bakedPathOf(path);
  const line = useMemo(() => {
    const geometry = new BufferGeometry();
    geometry.setAttribute('position', new BufferAttribute(baked.points, 3));
    geometry.setDrawRange(0, baked.count);
    const object = new Line(geometry, lineMaterial);
    object.frustumCulled = false;
    object.renderOrder = 12;
    return object;
  }, [baked]);
  line.material = highlighted ? lineMaterial : fadedMaterial;
  const handles = useMemo(() => {
    const geometry = new BufferGeometry();
    geometry.setAttribute('position', new BufferAttribute(Float32Array.from(path.points.flat()), 3));
    const object = new Points(geometry, handleMaterial);
    object.frustumCulled = false;
    object.renderOrder = 13;
    object.userData.pathHandles = path.id;
    return object;
  }, [path.points, path.id]);
  const corners = useMemo(() => {
    const cornerPoints = (path.corners ?? []).flatMap((c) => path.points[c] ?? []);
    if (cornerPoints.length === 0) return null;
    const geometry = new BufferGeometry();
    geometry.setAttribute('position', new BufferAttribute(Float32Array.from(cornerPoints), 3));
    const object = new Points(geometry, cornerMaterial);
    object.frustumCulled = false;
    // Under the handles (which take the picks), over the line.
    object.renderOrder = 12.5;
    object.raycast = () => {};
    return object;
  }, [path.points, path.corners]);
  const selected = useMemo(() => {
    const point = selectedIndex === null ? null : path.points[selectedIndex];
    if (!point) return null;
    const geometry = new BufferGeometry();
    geometry.setAttribute('position', new BufferAttribute(Float32Array.from(point), 3));
    const object = new Points(geometry, selectedMaterial);
    object.renderOrder = 14;
    object.raycast = () => {};
    return object;
  }, [path.points, selectedIndex]);
  useEffect(() => () => line.geometry.dispose(), [line]);
  useEffect(() => () => handles.geometry.dispose(), [handles]);
  useEffect(() => () => selected?.geometry.dispose(), [selected]);
  useEffect(() => () => corners?.geometry.dispose(), [corners]);

  const onHandleDown = (event: ThreeEvent<PointerEvent>) => {
    if (event.nativeEvent.button !== 0 || event.nativeEvent.shiftKey || event.index === undefined) return;
    event.stopPropagation();
    const index = event.index;
    const anchor = path.points[index]!;
    useUi.getState().selectVertex({ pathId: path.id, index });
    dragOnPlane(event.nativeEvent, context, anchor, 'move path vertex', (doc, d) => moveVertex(doc, path.id, index, [anchor[0] + d[0], anchor[1] + d[1], anchor[2] + d[2]]));
  };
  const onHandleDoubleClick = (event: ThreeEvent<MouseEvent>) => {
    if (event.index === undefined) return;
    event.stopPropagation();
    toggleCorner(path.id, event.index);
  };
  const onLineDown = (event: ThreeEvent<PointerEvent>) => {
    if (event.nativeEvent.button !== 0 || event.nativeEvent.shiftKey) return;
    // A press on a handle is the handle's, even where the line passes under it.
    if (event.intersections.some((hit) => hit.object.userData.pathHandles === path.id)) return;
    event.stopPropagation();
    const point: Vec3 = [event.point.x, event.point.y, event.point.z];
    const { segment } = nearestSegment(baked, event.point);
    dragOnPlane(event.nativeEvent, context, point, 'move path', (doc, d) => translatePath(doc, path.id, d), () => {
      // A click on the line adds a vertex there.
      useScene.getState().apply((doc) => insertVertex(doc, path.id, segment + 1, point), 'add path vertex');
      useUi.getState().selectVertex({ pathId: path.id, index: segment + 1 });
    });
  };

  return (
    <>
      <primitive object={line} onPointerDown={highlighted ? onLineDown : undefined} onClick={highlighted ? stop : undefined} />
      {highlighted && corners && <primitive object={corners} />}
      {highlighted && <primitive object={handles} onPointerDown={onHandleDown} onClick={stop} onDoubleClick={onHandleDoubleClick} />}
      {highlighted && selected && <primitive object={selected} />}
    </>
  );
}

/** Makes a vertex a corner, or a corner smooth: one undo step, said in the status line. */
function toggleCorner(pathId: string, index: number): void {
  const path = useScene.getState().doc.paths.find((p) => p.id === pathId);
  if (!path || index >= path.points.length) return;
  const corner = !isCorner(path, index);
  useScene.getState().apply((doc) => setVertexCorner(doc, pathId, index, corner), corner ? 'make vertex a corner' : 'make vertex smooth');
  useUi.getState().selectVertex({ pathId, index });
  useUi.getState().setStatus(`Vertex ${index + 1} is ${corner ? 'a corner' : 'smooth'}`);
}

/** The selected object's place on its path at the playhead: read per frame from the engine's motion context. */
function PlayheadMarker({ objectId }: { objectId: string }) {
  const marker = useMemo(() => {
    const geometry = new BufferGeometry();
    geometry.setAttribute('position', new BufferAttribute(new Float32Array(3), 3));
    const object = new Points(geometry, markerMaterial);
    object.frustumCulled = false;
    object.renderOrder = 15;
    object.raycast = () => {};
    object.visible = false;
    return object;
  }, []);
  useEffect(() => () => marker.geometry.dispose(), [marker]);
  const at = useMemo(() => new Vector3(), []);
  // After the pose driver's evaluation (priority -1), before the render (1).
  useFrame(() => {
    const doc = useScene.getState().doc;
    let o = -1;
    for (let i = 0; i < doc.objects.length; i++) if (doc.objects[i]!.id === objectId) o = i;
    const motion = o >= 0 ? compiledSceneOf(doc).frames[o]?.motion : undefined;
    marker.visible = !!motion?.path;
    if (!motion?.path) return;
    samplePathAt(motion.path, motion, at);
    const position = marker.geometry.getAttribute('position') as BufferAttribute;
    at.toArray(position.array as Float32Array, 0);
    position.needsUpdate = true;
  }, 0);
  return <primitive object={marker} />;
}

/** The paths drawn highlighted (the selected object's, and a selected Motion Path clip's) and whose playhead dot shows. */
function highlightedPaths(doc: SceneDoc, clipId: string | null, objectId: string | null): { pathIds: string[]; markerObject: string | null } {
  const ids = new Set(objectId ? pathsOfObject(doc, objectId) : []);
  const fromClip = clipPathId(doc, clipId);
  if (fromClip) ids.add(fromClip);
  // The dot is for the object whose path is shown: the selected object's, or a Motion Path clip's.
  const clipTarget = fromClip ? findClip(doc, clipId!)?.track.target : undefined;
  return { pathIds: [...ids], markerObject: objectId ?? (clipTarget?.kind === 'object' ? clipTarget.id : null) };
}

export function PathLayer() {
  const paths = useScene((state) => state.doc.paths);
  const clipId = useUi((state) => state.selectedClipIds[0] ?? null);
  const objectId = useUi((state) => state.selectedObjectIds[0] ?? null);
  const selectedVertex = useUi((state) => state.selectedVertex);
  const camera = useThree((state) => state.camera);
  const element = useThree((state) => state.gl.domElement);
  const context = useMemo(() => ({ camera, element }), [camera, element]);
  const { pathIds, markerObject } = useSceneValue((doc) => highlightedPaths(doc, clipId, objectId));

  useEffect(() => {
    // Shift-click on the working plane adds a vertex; taken before the scene's own handlers (capture),
    // so it neither selects an object nor pans the camera.
    const host = element.parentElement ?? element;
    let swallowClick = false;
    const onDown = (event: PointerEvent) => {
      if (!event.shiftKey || event.button !== 0) return;
      const doc = useScene.getState().doc;
      const where = insertionPoint(doc);
      if (!where) return;
      const path = doc.paths.find((p) => p.id === where.pathId)!;
      const at = pointerOnPlane(event.clientX, event.clientY, element, camera, useUi.getState().workingPlane, path.points[where.after]!);
      if (!at) return;
      event.stopPropagation();
      event.preventDefault();
      swallowClick = true;
      const index = where.after + 1;
      useScene.getState().apply((d) => insertVertex(d, where.pathId, index, at), 'add path vertex');
      useUi.getState().selectVertex({ pathId: where.pathId, index });
    };
    const onClick = (event: MouseEvent) => {
      if (!swallowClick) return;
      swallowClick = false;
      event.stopPropagation();
    };
    const onKey = (event: KeyboardEvent) => {
      const { selectedVertex } = useUi.getState();
      if (!selectedVertex || isTextEntry(event.target) || event.ctrlKey || event.metaKey) return;
      if (event.key === 'Escape') {
        useUi.getState().selectVertex(null);
        return;
      }
      if (event.key === 'c' || event.key === 'C') {
        event.preventDefault();
        event.stopImmediatePropagation();
        toggleCorner(selectedVertex.pathId, selectedVertex.index);
        return;
      }
      if (event.key !== 'Delete' && event.key !== 'Backspace') return;
      // The vertex, not the selected clip: stop the timeline's Delete.
      event.preventDefault();
      event.stopImmediatePropagation();
      const store = useScene.getState();
      const before = store.doc;
      store.apply((doc) => deleteVertex(doc, selectedVertex.pathId, selectedVertex.index), 'delete path vertex');
      if (useScene.getState().doc === before) useUi.getState().setStatus('A path keeps at least two vertices');
      else useUi.getState().selectVertex(null);
    };
    host.addEventListener('pointerdown', onDown, true);
    host.addEventListener('click', onClick, true);
    window.addEventListener('keydown', onKey, true);
    return () => {
      host.removeEventListener('pointerdown', onDown, true);
      host.removeEventListener('click', onClick, true);
      window.removeEventListener('keydown', onKey, true);
    };
  }, [camera, element]);

  return (
    <>
      {paths.map((path) => (
        <PathView
          key={path.id}
          path={path}
          highlighted={pathIds.includes(path.id)}
          selectedIndex={selectedVertex?.pathId === path.id ? selectedVertex.index : null}
          context={context}
        />
      ))}
      {markerObject && <PlayheadMarker objectId={markerObject} />}
    </>
  );
}
