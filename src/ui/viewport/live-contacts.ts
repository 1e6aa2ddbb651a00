// paper §4.1 "detects collisions between objects when the timeline is being played": the contacts
// of the frame on screen, checked on the main thread from the poses the viewport just drew (the
// sweep worker finds the same at every frame; tests/unit/collisions.test.ts checks they agree).
import { CollisionWorld } from '../../engine/collision/world';

/** Stepped by the pose driver each frame drawn; read by the contact arrows. */
export const liveContacts = new CollisionWorld();
