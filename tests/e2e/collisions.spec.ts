import { expect, test, type Page } from '@playwright/test';
import { findColour, laneGeometry, openApp, openFirstDemo, setTime } from './canvas';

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

test('hovering a marker names the other object and shows the point and normal; clicking it moves the playhead there', async ({ page }) => {
  await openFirstDemo(page);
  const markers = ballMarkers(page);
  await expect(markers).toHaveCount(4);
  await floorRow(page).locator('.contact-marker').nth(1).hover();
  const floorDetails = page.getByRole('tooltip');
  await expect(floorDetails).toContainText('Contact with Ball');
  // The contact vertex is a corner: the ball strikes the floor and leaves it within the frame.
  await expect(floorDetails).toContainText('Frame 56 (1.87 s)');
  await page.mouse.move(5, 5);
  await expect(page.getByRole('tooltip')).toHaveCount(0);

  await markers.nth(1).hover();
  const details = page.getByRole('tooltip');
  await expect(details).toContainText('Contact with Floor');
  await expect(details).toContainText(/Point \(-0\.(3\d|40), 0\.0\d, 0\.00\)/); // at the contact vertex (-0.40, 0, 0), within the collider's fit
  await expect(details).toContainText('Normal (0.00, 1.00, 0.00)'); // the floor pushes the ball up
  await markers.nth(1).click();
  await expect(page.getByRole('slider', { name: 'Time' })).toHaveAttribute('aria-valuetext', '1.87 s · frame 56');
  // Selected, its details stay open after the pointer leaves.
  await page.mouse.move(5, 5);
  await page.waitForTimeout(400);
  await expect(page.getByRole('tooltip')).toContainText('Contact with Floor');
});

test('at a selected marker’s contact the viewport draws its point and normal, and names who touches whom; elsewhere nothing', async ({ page }) => {
  await openFirstDemo(page);
  await setTime(page, 1);
  expect((await findColour(page, 'magenta')).count).toBe(0);
  await expect(page.getByTestId('live-contacts')).toHaveText('');
  await setTime(page, 56 / 30);
  await expect(page.getByTestId('live-contacts')).toHaveText('Touching: Floor – Ball');
  expect((await findColour(page, 'magenta')).count).toBe(0); // no marker chosen: no arrow over the scene
  await ballMarkers(page).nth(1).click(); // selects it, and the playhead goes to frame 56
  await page.mouse.move(5, 5);
  await expect.poll(async () => (await findColour(page, 'magenta')).count).toBeGreaterThan(150);
  const arrow = await findColour(page, 'magenta');
  const ball = await findColour(page, 'red');
  // The arrow stands at the ball's bottom and points up through it.
  expect(Math.abs(arrow.x - (ball.minX + ball.maxX) / 2)).toBeLessThan(12);
  expect(arrow.maxY).toBeGreaterThan(ball.maxY - 8);
  expect(arrow.minY).toBeLessThan(ball.maxY);
  await page.screenshot({ path: 'test-results/collisions-contact.png' });
  // Off the contact: no arrow.
  await setTime(page, 1);
  expect((await findColour(page, 'magenta')).count).toBe(0);
});

test('moving the ball’s motion path clip moves its markers with it', async ({ page }) => {
  await openFirstDemo(page);
  await expect(ballMarkers(page).first()).toHaveAccessibleName('Contact with Floor at 0.77 s');
  const { zoom } = await laneGeometry(page);
  const clip = ballRow(page).getByRole('button', { name: 'Motion Path »' });
  const box = (await clip.boundingBox())!;
  await page.keyboard.down('Alt'); // no snapping: exactly half a second
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.down();
  await page.mouse.move(box.x + box.width / 2 + 0.5 * zoom, box.y + box.height / 2, { steps: 8 });
  await page.mouse.up();
  await page.keyboard.up('Alt');
  await expect(ballMarkers(page).first()).toHaveAccessibleName('Contact with Floor at 1.27 s');
  expect(await markerTime(page, ballMarkers(page).first())).toBeCloseTo(38 / 30, 1);
  await expect(floorRow(page).locator('.contact-marker').first()).toHaveAccessibleName('Contact with Ball at 1.27 s');
});

test('a clip edge dragged near a marker snaps to it', async ({ page }) => {
  await openFirstDemo(page);
  await expect(ballMarkers(page)).toHaveCount(4);
  // Let the sweep land: its markers replace the ones drawn faded meanwhile.
  await expect(page.locator('.contact-marker.stale')).toHaveCount(0);
  // The fish's second Bend clip ends at 2.5 s; the ball's third contact starts a little later.
  const marker = ballMarkers(page).nth(2);
  const markerBox = (await marker.boundingBox())!;
  const markerX = markerBox.x + markerBox.width / 2;
  const seconds = (await marker.getAttribute('aria-label'))!.match(/at (\d\.\d\d) s/)![1];
  const bend = page.getByRole('button', { name: 'Bend «' });
  const box = (await bend.boundingBox())!;
  const y = box.y + box.height / 2;
  await page.mouse.move(box.x + box.width - 2, y);
  await page.mouse.down();
  // 6 px short of the marker: nearer a frame of its own, but within snapping distance.
  await page.mouse.move(markerX - 6, y, { steps: 8 });
  await page.mouse.up();
  await expect(bend).toHaveAttribute('title', new RegExp(`1\\.50–${seconds!.replace('.', '\\.')} s`));
  expect(Number(seconds)).toBeGreaterThan(2.55);
});

test('“Add squash here” on a marker adds a squash centred on the contact with stretches around it, and the ball pauses on the impact', async ({ page }) => {
  await openFirstDemo(page);
  await expect(ballMarkers(page)).toHaveCount(4);
  await setTime(page, 54 / 30);
  const before = await findColour(page, 'red');
  await ballMarkers(page).nth(1).hover();
  await page.getByRole('tooltip').getByRole('button', { name: 'Add squash here' }).click();
  const row = ballRow(page);
  await expect(row.getByRole('button', { name: 'Stretch »' })).toHaveCount(1);
  await expect(row.getByRole('button', { name: 'Squash »' })).toHaveCount(1);
  await expect(row.getByRole('button', { name: 'Stretch «' })).toHaveCount(1);
  await expect(page.locator('.tl-status')).toHaveText('Added a squash at the contact at 1.87 s, with stretches around it.');
  // Centred on the contact (frame 56, 1.87 s): 1.78–1.95 s.
  await expect(row.getByRole('button', { name: 'Squash »' })).toHaveAttribute('title', /1\.78–1\.95 s/);
  // The squash pauses the path: the ball's centre holds still across it, and it is squashed (wider than tall).
  // Frames 55 and 57 lie a frame either side of the contact, equally squashed.
  await setTime(page, 55 / 30);
  const early = await findColour(page, 'red');
  await setTime(page, 57 / 30);
  const late = await findColour(page, 'red');
  expect(Math.abs((early.minX + early.maxX) / 2 - (late.minX + late.maxX) / 2)).toBeLessThan(3);
  await setTime(page, 56 / 30);
  const squashed = await findColour(page, 'red');
  const ratio = (b: typeof squashed) => (b.maxX - b.minX) / (b.maxY - b.minY);
  expect(ratio(squashed)).toBeGreaterThan(1.3 * ratio(before));
  // The markers follow the new clips: the ball sits on the floor through the pause.
  await expect(ballMarkers(page).nth(1)).toHaveAccessibleName(/Contact with Floor at 1\.(7|8)\d s/);
  // A second squash at the same contact is refused, saying why.
  await ballMarkers(page).nth(1).click({ button: 'right' });
  await page.getByRole('menuitem', { name: 'Add squash here' }).click();
  await expect(page.locator('.tl-status')).toHaveText(/Ball already has a Squash & Stretch clip at 1\.\d\d s\./);
  await expect(row.getByRole('button', { name: 'Squash »' })).toHaveCount(1);
});

test('an object that is not a collider gets no markers, and the choice is undoable', async ({ page }) => {
  await openFirstDemo(page);
  await expect(ballMarkers(page)).toHaveCount(4);
  await page.getByRole('button', { name: /^Floor\s*floor$/ }).click();
  const collider = page.getByRole('checkbox', { name: 'Collider' });
  await expect(collider).toBeChecked();
  await collider.uncheck();
  await expect(ballMarkers(page)).toHaveCount(0);
  await page.getByRole('button', { name: 'Undo' }).click();
  await expect(ballMarkers(page)).toHaveCount(4);
});
