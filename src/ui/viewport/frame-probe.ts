// Opt-in timing probe for the e2e figures: when a page defines `window.__swayFrameTimes` (an
// array), every frame appends when it started (before evaluation) and when it was drawn, as
// pairs [start, drawn, start, drawn, …]. Off (one property read) otherwise.
declare global {
  interface Window {
    __swayFrameTimes?: number[];
  }
}

const times = () => (typeof window === 'undefined' ? undefined : window.__swayFrameTimes);

export function recordFrameStart(): void {
  times()?.push(performance.now());
}

export function recordFrameDrawn(): void {
  times()?.push(performance.now());
}
