// A mesh's look lives while the mesh is mounted, and a moment after (render/object-look.ts says
// why); a look whose mesh is mounted again before then (StrictMode's second mount) is kept.
import { useEffect } from 'react';
import { disposeLookSoon, keepLook, type ObjectLook } from '../../render/object-look';

export function useLookLifetime(look: ObjectLook): void {
  useEffect(() => {
    keepLook(look);
    return () => disposeLookSoon(look);
  }, [look]);
}
