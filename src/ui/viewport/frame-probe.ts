// Opt-in timing probe for the e2e figures: when a page defines `window.__swayFrameTimes` (an
// array), every frame appends when it started (before evaluation) and when it was drawn, as
// pairs [start, drawn, start, drawn, …]. Off (one property read) otherwise.
// Likewise `window.__swayShaderPrograms` (a number): set after each frame to how many shader
// programs the page has compiled so far (three numbers them in order; opening a scene should
// compile none, nor delete one that it then compiles again).
declare global {
  interface Window {
    __swayFrameTimes?: number[];
    __swayShaderPrograms?: number;
  }
}

const times = () => (typeof window === 'undefined' ? undefined : window.__swayFrameTimes);

export function recordFrameStart(): void {
  times()?.push(performance.now());
}

export function recordFrameDrawn(): void {
  times()?.push(performance.now());
}

export function recordShaderPrograms(programs: readonly { id: number }[] | null): void {
  if (typeof window === 'undefined' || window.__swayShaderPrograms === undefined || !programs) return;
  let compiled = 0;
  for (const program of programs) compiled = Math.max(compiled, program.id + 1);
  window.__swayShaderPrograms = Math.max(window.__swayShaderPrograms, compiled);
}
