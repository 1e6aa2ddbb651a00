import { useRef } from 'react';
import { usePlayback } from '../../store/playback';
import { useUi } from '../../store/ui-store';
import { useStoreSubscription } from '../hooks/useStoreSubscription';
import { HEADER_WIDTH } from './geometry';

/**
 * The playhead line across ruler and lanes. It follows the playback store by subscription and
 * moves itself by a transform, so scrubbing and playback render no React component.
 */
export function Playhead() {
  const line = useRef<HTMLDivElement>(null);
  useStoreSubscription(() => {
    const x = HEADER_WIDTH + usePlayback.getState().time * useUi.getState().zoom;
    if (line.current) line.current.style.transform = `translateX(${x}px)`;
  }, [usePlayback, useUi]);
  return <div ref={line} className="playhead" aria-hidden="true" />;
}
