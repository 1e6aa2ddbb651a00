// Probes for the e2e figures: the app's opt-in frame probe (window.__swayFrameTimes, pairs of
// frame start and drawn times) and a React commit counter through the DevTools hook, walking only
// the fibers that re-rendered in each commit.
import type { Page } from '@playwright/test';

type ProbeWindow = { __swayFrameTimes: number[]; __swayLastPointer: number; __swayRenderCounts: number[]; __swayRenderPlaces: string[][] };

export async function installFigureProbes(page: Page): Promise<void> {
  await page.addInitScript(() => {
    const w = window as unknown as Record<string, unknown>;
    w.__swayFrameTimes = [];
    const renders: number[] = [];
    w.__swayRenderCounts = renders;
    // Where each rendered component is on the page (the production build's component names are
    // minified): its first DOM element's region, a node of the graph by id, a clip by its name.
    const places: string[][] = [];
    w.__swayRenderPlaces = places;
    const COMPONENT_TAGS = new Set([0, 1, 11, 14, 15]);
    const PERFORMED_WORK = 1;
    type Fiber = { tag: number; flags: number; child: Fiber | null; sibling: Fiber | null; alternate: Fiber | null };
    const HOST_TAGS = new Set([5, 26, 27]);
    const placeOf = (fiber: Fiber): string => {
      let element: Element | null = null;
      const stack: Fiber[] = [fiber];
      while (stack.length && !element) {
        const next = stack.pop()!;
        const state = (next as unknown as { stateNode: unknown }).stateNode;
        if (HOST_TAGS.has(next.tag) && state instanceof Element) element = state;
        else if (next.child) for (let c: Fiber | null = next.child; c; c = c.sibling) stack.push(c);
      }
      for (let up = (fiber as unknown as { return: Fiber | null }).return; !element && up; up = (up as unknown as { return: Fiber | null }).return) {
        const state = (up as unknown as { stateNode: unknown }).stateNode;
        if (HOST_TAGS.has(up.tag) && state instanceof Element) element = state;
      }
      if (!element) return 'viewport scene'; // react-three-fiber's own root: three.js objects, no DOM
      const node = element.closest('.react-flow__node');
      if (node) return `graph node ${node.getAttribute('data-id')}`;
      const clip = element.closest('.clip');
      if (clip) return `clip ${clip.getAttribute('aria-label')?.split(',')[0]}`;
      const region = element.closest('[aria-label]');
      return region ? `${region.getAttribute('aria-label')}` : element.tagName.toLowerCase();
    };
    const walk = (fiber: Fiber | null, where: string[]): number => {
      let count = 0;
      for (let node = fiber; node; node = node.sibling) {
        const before = node.alternate;
        if (COMPONENT_TAGS.has(node.tag) && (!before || (node.flags & PERFORMED_WORK) !== 0)) {
          count++;
          where.push(placeOf(node));
        }
        // An untouched subtree keeps the very same child fibers: nothing below it rendered.
        if (!before || node.child !== before.child) count += walk(node.child, where);
      }
      return count;
    };
    w.__REACT_DEVTOOLS_GLOBAL_HOOK__ = {
      supportsFiber: true,
      renderers: new Map(),
      inject: () => 1,
      checkDCE: () => {},
      onScheduleFiberRoot: () => {},
      onCommitFiberUnmount: () => {},
      onPostCommitFiberRoot: () => {},
      onCommitFiberRoot: (_id: number, root: { current: Fiber }) => {
        const current = root.current;
        const where: string[] = [];
        renders.push(current.alternate ? walk(current.child, where) : -1);
        places.push(where);
      },
    };
    window.addEventListener('pointermove', (event) => (w.__swayLastPointer = event.timeStamp), { capture: true });
  });
}

export const commitCount = (page: Page) => page.evaluate(() => (window as unknown as ProbeWindow).__swayRenderCounts.length);

/** Components rendered in the commits since `from` (commitCount before the step). */
export async function rendersSince(page: Page, from: number): Promise<number> {
  const counts = await page.evaluate((start) => (window as unknown as ProbeWindow).__swayRenderCounts.slice(start), from);
  return counts.reduce((sum, n) => sum + Math.max(0, n), 0);
}

/** Where the components rendered in the commits since `from` are, each place once. */
export async function renderPlacesSince(page: Page, from: number): Promise<string[]> {
  const places = await page.evaluate((start) => (window as unknown as ProbeWindow).__swayRenderPlaces.slice(start).flat(), from);
  return [...new Set(places)].sort();
}

/** [pointer event → frame drawn, frame start → drawn] of the first frame started after the last pointer event; then clears the frame log. */
export async function frameAfterPointer(page: Page): Promise<[number, number]> {
  const result = await page.evaluate(
    () =>
      new Promise<[number, number]>((resolve, reject) => {
        const w = window as unknown as ProbeWindow;
        const since = performance.now();
        const check = () => {
          if (performance.now() - since > 5000) return reject(new Error('no frame was drawn after the pointer event'));
          const times = w.__swayFrameTimes;
          for (let i = 0; i + 1 < times.length; i += 2) {
            if (times[i]! >= w.__swayLastPointer) return resolve([times[i + 1]! - w.__swayLastPointer, times[i + 1]! - times[i]!]);
          }
          requestAnimationFrame(check);
        };
        check();
      }),
  );
  await page.evaluate(() => ((window as unknown as ProbeWindow).__swayFrameTimes.length = 0));
  return result;
}
