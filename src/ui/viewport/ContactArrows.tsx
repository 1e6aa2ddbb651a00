// Draws the contact of the hovered or selected event marker while the frame on screen is in it
// (paper §4.1: "collision point, and collision direction (normal)"): a dot at the contact point and
// an arrow along the normal, into the marker's row object, drawn over the models. Only that pair's:
// a duck standing on the floor would otherwise carry an arrow all the time. A pool of meshes
// placed each frame; no allocation, no React render per frame. The readout beside the canvas
// names who touches whom (every pair), rewritten only when that changes.
import { useFrame, useThree } from '@react-three/fiber';
import { useEffect, useMemo, type RefObject } from 'react';
import { ConeGeometry, CylinderGeometry, Group, Mesh, MeshBasicMaterial, SphereGeometry, Vector3 } from 'three';
import type { ContactMarker } from '../../engine/collision/sweep';
import { useContacts, type ContactsState } from '../../store/contacts';
import { useScene } from '../../store/scene-store';
import { useStoreSubscription } from '../hooks/useStoreSubscription';
import { liveContacts } from './live-contacts';

const MAX_SHOWN = 8;
const ARROW_LENGTH = 0.7;
const noRaycast = () => null;
const up = new Vector3(0, 1, 0);
const direction = new Vector3();

function makeArrows() {
  // Magenta: apart from the scene's colours and from the pixel classes the e2e tests read.
  const material = new MeshBasicMaterial({ color: '#e021c4', depthTest: false, transparent: true });
  const dot = new SphereGeometry(0.06, 12, 8);
  const shaft = new CylinderGeometry(0.022, 0.022, ARROW_LENGTH * 0.75, 8).translate(0, ARROW_LENGTH * 0.375, 0);
  const head = new ConeGeometry(0.07, ARROW_LENGTH * 0.25, 12).translate(0, ARROW_LENGTH * 0.875, 0);
  const arrows = Array.from({ length: MAX_SHOWN }, () => {
    const group = new Group();
    for (const geometry of [dot, shaft, head]) {
      const mesh = new Mesh(geometry, material);
      mesh.raycast = noRaycast;
      mesh.renderOrder = 20;
      group.add(mesh);
    }
    group.visible = false;
    return group;
  });
  const root = new Group();
  root.add(...arrows);
  return { root, arrows, dispose: () => [material, dot, shaft, head].forEach((d) => d.dispose()) };
}

export function ContactArrows({ readout }: { readout: RefObject<HTMLDivElement | null> }) {
  const { root, arrows, dispose } = useMemo(makeArrows, []);
  useEffect(() => dispose, [dispose]);
  const shown = useMemo(
    (): { signature: number; objects: readonly unknown[] | null; focus: ContactsState['hovered']; marker: ContactMarker | undefined } => ({ signature: -1, objects: null, focus: null, marker: undefined }),
    [],
  );
  // The viewport draws on demand: hovering or selecting a marker asks for a frame. The marker in
  // focus is looked up here, when it changes, not in every frame.
  const invalidate = useThree((state) => state.invalidate);
  useStoreSubscription(() => {
    const { hovered, selected, markers } = useContacts.getState();
    const focus = (shown.focus = hovered ?? selected);
    shown.marker = focus ? markers.find((m) => m.id === focus.markerId) : undefined;
    invalidate();
  }, [useContacts]);

  useFrame(() => {
    const count = liveContacts.contactCount;
    const { focus, marker } = shown;
    const objects = useScene.getState().doc.objects;
    let signature = count;
    let drawn = 0;
    for (let i = 0; i < count; i++) {
      const contact = liveContacts.contact(i);
      signature = (signature * 31 + contact.a * 7919 + contact.b) | 0;
      if (!marker || !focus || drawn === MAX_SHOWN || objects[contact.a]?.id !== marker.a || objects[contact.b]?.id !== marker.b) continue;
      const arrow = arrows[drawn++]!;
      // The stored normal points from b into a: into a when a is the marker's row object.
      direction.copy(contact.normal).multiplyScalar(focus.objectId === marker.a ? 1 : -1);
      arrow.position.copy(contact.point);
      arrow.quaternion.setFromUnitVectors(up, direction);
    }
    for (let i = 0; i < MAX_SHOWN; i++) arrows[i]!.visible = i < drawn;
    // Rewritten when the pairs change, or the objects they name (another scene opened, a rename).
    if ((signature !== shown.signature || objects !== shown.objects) && readout.current) {
      shown.signature = signature;
      shown.objects = objects;
      const names: string[] = [];
      for (let i = 0; i < count; i++) {
        const contact = liveContacts.contact(i);
        names.push(`${objects[contact.a]?.name ?? '?'} – ${objects[contact.b]?.name ?? '?'}`);
      }
      readout.current.textContent = count ? `Touching: ${names.join(', ')}` : '';
    }
  }, 0);

  return <primitive object={root} />;
}
