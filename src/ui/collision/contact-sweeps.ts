// Keeps the event markers up to date with the document: each new document is sent to the sweep
// worker, and its markers are cached per document (an undo finds its markers at once). While a
// sweep runs, the timeline keeps showing the last markers. A drag (a gesture) changes the document
// at every pointer move: it is swept once, on drop, so that the sweep does not take a core from
// the drag on every move (the last markers show meanwhile, marked stale).
import type { ContactMarker } from '../../engine/collision/sweep';
import type { SceneDoc } from '../../engine/schema';
import { useContacts } from '../../store/contacts';
import { useScene } from '../../store/scene-store';
import { useUi } from '../../store/ui-store';
import { sceneJson } from '../../io/scene-json';
import type { SweepMessage, SweepReply } from './sweep-protocol';

const cache = new WeakMap<SceneDoc, ContactMarker[]>();

export function watchContacts(): () => void {
  const worker = new Worker(new URL('./sweep.worker.ts', import.meta.url), { type: 'module' });
  const requested = new Map<number, SceneDoc>();
  let nextId = 0;

  const failed = (error: string) => {
    useContacts.setState({ sweeping: false, error });
    useUi.getState().setStatus(`Contacts could not be found: ${error}`);
  };
  const show = (doc: SceneDoc) => {
    const markers = cache.get(doc);
    if (markers) useContacts.setState({ markers, sweptDoc: doc, sweeping: false, error: null });
    return markers !== undefined;
  };
  let lastRequested: SceneDoc | null = null;
  // The document is sent in a task of its own, not in the one that changed it (opening a scene at
  // the clip limit is long enough already); documents that follow within that task are sent once.
  let unsent: SceneDoc | null = null;
  let sendTimer: ReturnType<typeof setTimeout> | undefined;
  const send = () => {
    const doc = unsent;
    unsent = null;
    if (!doc) return;
    const id = nextId++;
    requested.set(id, doc);
    worker.postMessage({ id, text: sceneJson(doc) } satisfies SweepMessage);
  };
  const request = (doc: SceneDoc) => {
    if (show(doc)) {
      if (unsent) lastRequested = unsent = null;
      return;
    }
    if (doc === lastRequested) return;
    lastRequested = doc;
    if (!unsent) sendTimer = setTimeout(send, 0);
    unsent = doc;
    useContacts.setState({ sweeping: true });
  };
  worker.onmessage = (event: MessageEvent<SweepReply>) => {
    const reply = event.data;
    const doc = requested.get(reply.id);
    // Older requests were cancelled by this one's arrival.
    for (const id of requested.keys()) if (id <= reply.id) requested.delete(id);
    if (!doc) return;
    if ('error' in reply) {
      if (useScene.getState().doc === doc) failed(reply.error);
      return;
    }
    cache.set(doc, reply.markers);
    if (useScene.getState().doc === doc) show(doc);
  };
  worker.onerror = (event) => failed(event.message || 'the contact sweep stopped');

  request(useScene.getState().doc);
  const stop = useScene.subscribe((state, previous) => {
    if (state.gestureBase) {
      if (state.doc !== previous.doc && !useContacts.getState().sweeping) useContacts.setState({ sweeping: true });
      return;
    }
    if (state.doc !== previous.doc || previous.gestureBase) request(state.doc);
  });
  return () => {
    stop();
    clearTimeout(sendTimer);
    worker.terminate();
  };
}
