// The staging trail of the Duck dash demo's duck, measured on the canvas: what the trail adds
// behind the duck (to its left: it dashes towards +X) against the same frame with the track muted.
import type { Page } from '@playwright/test';
import { captureFrame, changedRegion, findColour, setTime, waitForColour, type ChangedRegion } from './canvas';

/**
 * Captures the frame at `time` with the Staging track muted (and turns it back on), and returns a
 * measure of the trail at `time` to call now and after each edit.
 */
export async function trailBehindDuck(page: Page, time: number): Promise<() => Promise<ChangedRegion>> {
  const mute = page.getByRole('button', { name: 'Mute Staging track of Duck' });
  await mute.click();
  await setTime(page, time);
  await waitForColour(page, 'yellow');
  await captureFrame(page, 'plain');
  await mute.click(); // a toggle: back on
  const duck = await findColour(page, 'yellow');
  return async () => {
    await setTime(page, time);
    await captureFrame(page, 'trailed');
    return changedRegion(page, 'plain', 'trailed', duck.minX - 2 * (duck.maxX - duck.minX), duck.minX);
  };
}
