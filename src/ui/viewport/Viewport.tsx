import { Canvas } from '@react-three/fiber';
import { Suspense, useEffect, useRef, useState } from 'react';
import { Object3D } from 'three';
import { useScene } from '../../store/scene-store';
import { useUi, type GizmoMode } from '../../store/ui-store';
import { TransformGizmo, gizmoEngaged } from './TransformGizmo';

const GIZMO_NAMES: Record<GizmoMode, string> = { translate: 'Move', rotate: 'Rotate', scale: 'Scale' };
import { MeshRegistry } from '../../render/mesh-registry';
import { DEFAULT_CAMERA, STAGE_BACKGROUND, configureRenderer, createStageLights } from '../../render/stage';
import { CustomModelMesh } from './CustomModelMesh';
import { ObjectMesh } from './ObjectMesh';
import { OrbitCamera } from './OrbitCamera';
import { PathLayer } from './PathLayer';
import { PoseDriver } from './PoseDriver';
import { ContactArrows } from './ContactArrows';

export function Viewport() {
  const objects = useScene((state) => state.doc.objects);
  const selectedId = useUi((state) => state.selectedObjectIds[0] ?? null);
  const [registry] = useState(() => new MeshRegistry());
  const [lights] = useState(createStageLights);
  const selected = objects.find((o) => o.id === selectedId);
  const mode = useUi((state) => state.gizmoMode);
  const contactReadout = useRef<HTMLDivElement>(null);
  useEffect(() => {
    const modes: Record<string, GizmoMode> = { w: 'translate', e: 'rotate', r: 'scale' };
    const onKey = (event: KeyboardEvent) => {
      const target = event.target as HTMLElement | null;
      if (event.ctrlKey || event.metaKey || event.altKey || target?.closest('input, textarea, select')) return;
      const next = modes[event.key.toLowerCase()];
      if (next) useUi.getState().setGizmoMode(next);
    };
    window.addEventListener('keydown', onKey);
    return () => window.removeEventListener('keydown', onKey);
  }, []);
  return (
    // A text alternative for the canvas (issue 24): the objects shown, and (the readout) who touches whom in the frame.
    <section className="viewport" data-testid="viewport" aria-label="Viewport" aria-describedby="viewport-description viewport-contacts">
      <p id="viewport-description" className="visually-hidden">
        The 3D view of the scene: {describeObjects(objects)}. Drag to orbit, click an object to select it.
      </p>
      <Canvas
        shadows="percentage"
        frameloop="demand"
        dpr={[1, 2]}
        // preserveDrawingBuffer keeps the last frame readable (pixel checks, snapshots).
        gl={{ preserveDrawingBuffer: true, antialias: true }}
        camera={{ position: DEFAULT_CAMERA.position, fov: DEFAULT_CAMERA.fov, near: DEFAULT_CAMERA.near, far: DEFAULT_CAMERA.far }}
        // The stage's renderer settings, as the exports and the player set them (render/stage.ts).
        // Then the stage's lights set up before the first frame (compiling nothing: an empty object
        // against the scene). three draws the shadow pass before it sets up a frame's lights, so on
        // a first frame the depth materials would compile for a stage without lights, and every
        // later one (an opened scene's, an added object's) a second program for the stage with them;
        // on a software renderer the first such frame stalls the page about 100 ms.
        onCreated={({ gl, scene, camera }) => {
          configureRenderer(gl);
          gl.compile(new Object3D(), camera, scene);
        }}
        // Path lines and vertex handles are picked within a few centimetres (world units).
        raycaster={{ params: { Line: { threshold: 0.06 }, Points: { threshold: 0.12 } } as never }}
        onPointerMissed={() => !gizmoEngaged() && useUi.getState().selectObject(null)}
      >
        <color attach="background" args={[STAGE_BACKGROUND]} />
        <primitive object={lights} />
        <Suspense fallback={null}>
          {objects.map((object) =>
            object.model === 'custom' && object.custom ? (
              <CustomModelMesh key={object.id} object={object} selected={object.id === selectedId} registry={registry} />
            ) : (
              <ObjectMesh key={object.id} object={object} selected={object.id === selectedId} registry={registry} />
            ),
          )}
        </Suspense>
        <PathLayer />
        {selected && !selected.hidden && <TransformGizmo key={selected.id} object={selected} />}
        <PoseDriver registry={registry} />
        <ContactArrows readout={contactReadout} />
        <OrbitCamera />
      </Canvas>
      <div className="contact-readout" id="viewport-contacts" ref={contactReadout} data-testid="live-contacts" />
      {selected && !selected.hidden && (
        <div className="gizmo-modes" role="toolbar" aria-label="Gizmo">
          {(['translate', 'rotate', 'scale'] as const).map((m, i) => (
            <button key={m} type="button" aria-pressed={mode === m} onClick={() => useUi.getState().setGizmoMode(m)} title={`${GIZMO_NAMES[m]} ${selected.name} (${'WER'[i]})`}>
              {GIZMO_NAMES[m]}
            </button>
          ))}
        </div>
      )}
    </section>
  );
}

/** "Floor, Ball and Fish (hidden)": the objects, as the viewport's description names them. */
function describeObjects(objects: readonly { name: string; hidden: boolean }[]): string {
  const names = objects.map((o) => (o.hidden ? `${o.name} (hidden)` : o.name));
  if (names.length === 0) return 'no objects';
  return names.length === 1 ? names[0]! : `${names.slice(0, -1).join(', ')} and ${names[names.length - 1]}`;
}
