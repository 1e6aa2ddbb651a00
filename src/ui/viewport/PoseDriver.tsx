// Drives the viewport from the playhead: each drawn frame evaluates the engine and writes the
// poses into the meshes. Renders on demand: playhead or document changes request a frame, and
// playback requests the next one, so an idle scene costs nothing.
import { useFrame, useThree } from '@react-three/fiber';
import { useRef } from 'react';
import { evaluate } from '../../engine/evaluate';
import { advancePlayhead, usePlayback } from '../../store/playback';
import { useScene } from '../../store/scene-store';
import { useStoreSubscription } from '../hooks/useStoreSubscription';
import { recordFrameDrawn, recordFrameStart, recordShaderPrograms } from './frame-probe';
import { liveContacts } from './live-contacts';
import type { MeshRegistry } from '../../render/mesh-registry';

const MAX_FRAME_STEP = 0.1;

export function PoseDriver({ registry }: { registry: MeshRegistry }) {
  const invalidate = useThree((state) => state.invalidate);
  const wasPlaying = useRef(false);

  useStoreSubscription(() => invalidate(), [usePlayback, useScene]);

  useFrame((_, delta) => {
    recordFrameStart();
    const { doc } = useScene.getState();
    const { playing } = usePlayback.getState();
    // The clock runs while idle; the first frame of playback must not jump by the idle time.
    if (playing) advancePlayhead(wasPlaying.current ? Math.min(delta, MAX_FRAME_STEP) : 0, doc.settings.duration);
    wasPlaying.current = playing;
    const time = usePlayback.getState().time;
    const poses = evaluate(doc, time);
    registry.applyPoses(poses, time);
    liveContacts.step(doc, poses);
    if (playing) invalidate();
  }, -1);
  // After r3f's own render (priority 1 takes over rendering, so render here explicitly).
  useFrame(({ gl, scene, camera }) => {
    gl.render(scene, camera);
    recordFrameDrawn();
    recordShaderPrograms(gl.info.programs);
  }, 1);

  return null;
}
