// Opt-in timing probe for the e2e figures: when a page defines `window.__swayFrameTimes` (an
// array), every drawn frame appends its time. Off (one property read) otherwise.
declare global {
  interface Window {
    __swayFrameTimes?: number[];
  }
}

export function recordFrameDrawn(): void {
  const times = typeof window === 'undefined' ? undefined : window.__swayFrameTimes;
  if (times) times.push(performance.now());
}
