import { useEffect } from 'react';

interface Subscribable {
  subscribe(listener: () => void): () => void;
}

/**
 * Runs `update` now and whenever one of `stores` changes, outside React rendering: the way
 * per-frame things (playhead, readouts) follow the stores without re-rendering components.
 * `update` should read what it needs with getState().
 */
export function useStoreSubscription(update: () => void, stores: readonly Subscribable[]): void {
  useEffect(() => {
    update();
    const stops = stores.map((store) => store.subscribe(update));
    return () => stops.forEach((stop) => stop());
    // The stores and the update are fixed for a component's life.
  }, []);
}
