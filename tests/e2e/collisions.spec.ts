import { expect, test, type Page } from '@playwright/test';
import { findColour, laneGeometry, nextFrames, openApp, openFirstDemo, setTime } from './canvas';

// Event markers (issue 9, paper §4.1): contacts found before anyone presses play, shown on the
// rows of both objects, used to move the playhead, to snap clips and to add a squash.

const ballRow = (page: Page) => page.locator('.tl-group.object-group').filter({ has: page.locator('.row-name', { hasText: /^Ball$/ }) });
const floorRow = (page: Page) => page.locator('.tl-group.object-group').filter({ has: page.locator('.row-name', { hasText: /^Floor$/ }) });
const ballMarkers = (page: Page) => ballRow(page).locator('.object-row .contact-marker');

/** The frame a marker sits at, from where it is drawn on the lane. */
async function markerTime(page: Page, marker: ReturnType<Page['locator']>): Promise<number> {
  const { left, zoom } = await laneGeometry(page);
  const box = (await marker.boundingBox())!;
  return (box.x + box.width / 2 - left) / zoom;
}

test('the demo shows a marker at each of the ball’s four floor contacts, on both rows, before playing', async ({ page }) => {
  await openApp(page);
  await expect(ballMarkers(page)).toHaveCount(4);
  await expect(floorRow(page).locator('.object-row .contact-marker')).toHaveCount(4);
  await expect(ballMarkers(page).first()).toHaveAccessibleName('Contact with Floor at 0.70 s');
  await expect(floorRow(page).locator('.contact-marker').first()).toHaveAccessibleName('Contact with Ball at 0.70 s');
  // The fish swims above everything: no markers on its row.
  const fishRow = page.locator('.tl-group.object-group').filter({ has: page.locator('.row-name', { hasText: /^Fish$/ }) });
  await expect(fishRow.locator('.contact-marker')).toHaveCount(0);
  await page.screenshot({ path: 'test-results/collisions-demo.png' });
});
