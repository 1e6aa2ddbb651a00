// Places the selected object: three's TransformControls on a stand-in at the object's rest pose
// (where it stands before any clip moves it). A drag previews live and is one undo step; W, E and R
// switch between move, rotate and scale, as in three's editor and Unity. While a clip moves or
// turns the object away from its rest pose the gizmo hides (checked per frame, without React), so
// it never stands in the air where the object is not drawn.
import { useFrame, useThree } from '@react-three/fiber';
import { useEffect, useMemo } from 'react';
import { Object3D, type Event } from 'three';
import { TransformControls } from 'three/examples/jsm/controls/TransformControls.js';
import type { SceneObject, Vec3 } from '../../engine/schema';
import { compiledSceneOf } from '../../engine/evaluate';
import { setObjectTransform } from '../../store/object-edits';
import { useScene } from '../../store/scene-store';
import { useUi, type GizmoMode } from '../../store/ui-store';

const DEG = 180 / Math.PI;
const round = (v: number, digits = 3) => Number(v.toFixed(digits)) + 0;

let engaged: TransformControls | null = null;

/** Whether the pointer is on the gizmo: a click there must not select what is behind it, nor deselect. */
export function gizmoEngaged(): boolean {
  return engaged !== null && (engaged.dragging || engaged.axis !== null);
}

const LABELS: Record<GizmoMode, string> = { translate: 'move object', rotate: 'rotate object', scale: 'scale object' };

export function TransformGizmo({ object }: { object: SceneObject }) {
  const camera = useThree((state) => state.camera);
  const element = useThree((state) => state.gl.domElement);
  const scene = useThree((state) => state.scene);
  const invalidate = useThree((state) => state.invalidate);
  const orbit = useThree((state) => state.controls) as (Object3D & { enabled: boolean }) | null;
  const mode = useUi((state) => state.gizmoMode);
  const proxy = useMemo(() => new Object3D(), []);
  const controls = useMemo(() => new TransformControls(camera, element), [camera, element]);
  const objectId = object.id;

  useEffect(() => {
    const helper = controls.getHelper();
    scene.add(proxy);
    scene.add(helper);
    controls.attach(proxy);
    engaged = controls;
    const onChange = () => invalidate();
    const onDragging = (event: Event & { value?: unknown }) => {
      const dragging = event.value === true;
      if (orbit) orbit.enabled = !dragging;
      const store = useScene.getState();
      if (dragging) store.beginGesture(LABELS[controls.mode as GizmoMode]);
      else store.commitGesture();
    };
    const onObjectChange = () => {
      const position = proxy.position.toArray().map((v) => round(v)) as Vec3;
      const rotation = [proxy.rotation.x, proxy.rotation.y, proxy.rotation.z].map((r) => round(r * DEG, 2)) as Vec3;
      // A scale of zero or below would turn the object inside out: keep it a little above.
      const scale = proxy.scale.toArray().map((s) => Math.max(0.01, round(s))) as Vec3;
      useScene.getState().preview((doc) => setObjectTransform(doc, objectId, { position, rotation, scale }));
    };
    controls.addEventListener('change', onChange);
    controls.addEventListener('dragging-changed', onDragging);
    controls.addEventListener('objectChange', onObjectChange);
    return () => {
      controls.removeEventListener('change', onChange);
      controls.removeEventListener('dragging-changed', onDragging);
      controls.removeEventListener('objectChange', onObjectChange);
      if (controls.dragging) useScene.getState().commitGesture();
      if (orbit) orbit.enabled = true;
      controls.detach();
      scene.remove(helper);
      scene.remove(proxy);
      if (engaged === controls) engaged = null;
      controls.dispose();
      invalidate();
    };
  }, [controls, proxy, scene, orbit, invalidate, objectId]);

  useEffect(() => {
    controls.setMode(mode);
    invalidate();
  }, [controls, mode, invalidate]);

  // After the pose driver's evaluation (priority -1), before the render.
  useFrame(() => {
    if (controls.dragging) return;
    const doc = useScene.getState().doc;
    const index = doc.objects.findIndex((o) => o.id === objectId);
    const pose = index >= 0 ? compiledSceneOf(doc).poses[index] : undefined;
    const atRest = !pose || (pose.position.distanceToSquared(proxy.position) < 1e-8 && Math.abs(pose.quaternion.dot(proxy.quaternion)) > 1 - 1e-9);
    const helper = controls.getHelper();
    if (helper.visible !== atRest) {
      helper.visible = atRest;
      controls.enabled = atRest;
    }
  }, 0);

  // Follows the document (undo, typed fields) except while the gizmo itself is dragging.
  useEffect(() => {
    if (controls.dragging) return;
    proxy.position.set(...object.position);
    proxy.rotation.set(object.rotation[0] / DEG, object.rotation[1] / DEG, object.rotation[2] / DEG, 'XYZ');
    proxy.scale.set(...object.scale);
    proxy.updateMatrixWorld();
    invalidate();
  }, [controls, proxy, object.position, object.rotation, object.scale, invalidate]);

  return null;
}
