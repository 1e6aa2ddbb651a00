import { useThree } from '@react-three/fiber';
import { useEffect } from 'react';
import type { PerspectiveCamera } from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { sameCamera, type SavedCamera } from '../../engine/schema';
import { cameraViewOf, defaultCameraView, type CameraView } from '../../render/stage';
import { useScene } from '../../store/scene-store';

/** The running orbit controls, so a vertex drag or the gizmo can hold the camera still. */
export const orbitControls: { current: OrbitControls | null } = { current: null };

/** Where the viewport's camera stands and looks now (what an export frames), or the default. */
export function viewportCameraView(): CameraView {
  const controls = orbitControls.current;
  if (!controls) return defaultCameraView();
  const camera = controls.object as PerspectiveCamera;
  return { position: camera.position.clone(), target: controls.target.clone(), fov: camera.fov };
}

const mm = (v: number) => Math.round(v * 1000) / 1000 + 0;

/** The view as the document keeps it: millimetres, so a link stays short. */
function savedCameraOf(controls: OrbitControls): SavedCamera {
  const camera = controls.object as PerspectiveCamera;
  return { position: camera.position.toArray().map(mm) as SavedCamera['position'], target: controls.target.toArray().map(mm) as SavedCamera['target'], fov: camera.fov };
}

/**
 * Orbit (left drag), pan (right drag) and zoom (wheel) around the scene's centre. Where the camera
 * ends up is kept in the document (settings.camera, outside history), so a saved, shared or
 * exported scene opens as it was seen; opening a scene moves the camera to its own.
 */
export function OrbitCamera() {
  const camera = useThree((state) => state.camera);
  const element = useThree((state) => state.gl.domElement);
  const invalidate = useThree((state) => state.invalidate);
  const set = useThree((state) => state.set);
  useEffect(() => {
    const controls = new OrbitControls(camera, element);
    controls.maxPolarAngle = Math.PI * 0.495;
    controls.minDistance = 2;
    controls.maxDistance = 40;
    const show = (saved: SavedCamera | undefined) => {
      const view = cameraViewOf(saved);
      const perspective = camera as PerspectiveCamera;
      perspective.position.copy(view.position);
      perspective.fov = view.fov;
      perspective.updateProjectionMatrix();
      controls.target.copy(view.target);
      controls.update();
      invalidate();
    };
    show(useScene.getState().doc.settings.camera);
    const unsubscribe = useScene.subscribe((state, previous) => {
      const saved = state.doc.settings.camera;
      if (saved === previous.doc.settings.camera) return;
      // The document's camera changed without an orbit here (another scene opened): show it.
      if (!saved || !sameCamera(saved, savedCameraOf(controls))) show(saved);
    });
    const onChange = () => invalidate();
    const onEnd = () => useScene.getState().setCamera(savedCameraOf(controls));
    controls.addEventListener('change', onChange);
    controls.addEventListener('end', onEnd);
    orbitControls.current = controls;
    // Shared through r3f's state, so the transform gizmo can pause orbiting while it drags.
    set({ controls });
    return () => {
      if (orbitControls.current === controls) orbitControls.current = null;
      set({ controls: null });
      unsubscribe();
      controls.removeEventListener('change', onChange);
      controls.removeEventListener('end', onEnd);
      controls.dispose();
    };
  }, [camera, element, invalidate, set]);
  return null;
}
