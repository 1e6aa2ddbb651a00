import { useThree } from '@react-three/fiber';
import { useEffect } from 'react';
import type { PerspectiveCamera } from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { DEFAULT_CAMERA, defaultCameraView, type CameraView } from '../../render/stage';

/** The running orbit controls, so a vertex drag or the gizmo can hold the camera still. */
export const orbitControls: { current: OrbitControls | null } = { current: null };

/** Where the viewport's camera stands and looks now (what an export frames), or the default. */
export function viewportCameraView(): CameraView {
  const controls = orbitControls.current;
  if (!controls) return defaultCameraView();
  const camera = controls.object as PerspectiveCamera;
  return { position: camera.position.clone(), target: controls.target.clone(), fov: camera.fov };
}

/** Orbit (left drag), pan (right drag) and zoom (wheel) around the scene's centre. */
export function OrbitCamera() {
  const camera = useThree((state) => state.camera);
  const element = useThree((state) => state.gl.domElement);
  const invalidate = useThree((state) => state.invalidate);
  const set = useThree((state) => state.set);
  useEffect(() => {
    const controls = new OrbitControls(camera, element);
    controls.target.set(...DEFAULT_CAMERA.target);
    controls.maxPolarAngle = Math.PI * 0.495;
    controls.minDistance = 2;
    controls.maxDistance = 40;
    controls.update();
    const onChange = () => invalidate();
    controls.addEventListener('change', onChange);
    orbitControls.current = controls;
    // Shared through r3f's state, so the transform gizmo can pause orbiting while it drags.
    set({ controls });
    return () => {
      if (orbitControls.current === controls) orbitControls.current = null;
      set({ controls: null });
      controls.removeEventListener('change', onChange);
      controls.dispose();
    };
  }, [camera, element, invalidate, set]);
  return null;
}
