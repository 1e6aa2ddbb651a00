import { expect, test, type Locator, type Page } from '@playwright/test';
import { captureFrame, changedRegion, findColour, openApp, openFile, setTime, waitForColour } from './canvas';
import { settledBox } from './settle';
import { trailBehindDuck } from './trail-probe';

// The node graph (paper §4.1 "Node graph", §5.1–5.3, Figures 6 and 8) as a person uses it: open
// the panel beside the timeline, connect nodes by dragging between their handles, draw a curve,
// and check what the canvas and the timeline show.

const graph = (page: Page) => page.getByRole('region', { name: 'Node graph' });
/** A React Flow node of the panel, by the track it belongs to and its kind (and Action). */
const node = (page: Page, trackId: string, kind: string, action?: string) =>
  graph(page).locator(`.react-flow__node[data-id^="${trackId}|"]`).filter({ has: page.locator(`[data-node-kind="${kind}"]${action ? `[data-action="${action}"]` : ''}`) });

async function dragBetween(page: Page, from: Locator, to: Locator): Promise<void> {
  // After an edit the contact sweep runs again; let it land first, so the page is quiet for the drag.
  await expect(page.locator('.contact-marker.stale')).toHaveCount(0);
  const a = await settledBox(page, from);
  const b = await settledBox(page, to);
  await page.mouse.move(a.x + a.width / 2, a.y + a.height / 2);
  await page.mouse.down();
  await page.mouse.move((a.x + b.x) / 2, (a.y + b.y) / 2 + 10, { steps: 6 });
  await page.mouse.move(b.x + b.width / 2, b.y + b.height / 2, { steps: 6 });
  await page.mouse.up();
}

const handle = (n: Locator, side: 'source' | 'target') => n.locator(`.react-flow__handle.${side}`).first();

/** The highlighted cluster's Animation curve editor, once the panel has framed the cluster and it stays put. */
async function highlightedCurveEditor(page: Page): Promise<Locator> {
  const editor = graph(page).locator('.react-flow__node').filter({ has: page.locator('[data-node-kind="animation"].highlighted') }).getByRole('img', { name: 'Animation curve editor' });
  await settledBox(page, editor);
  return editor;
}

/** Presses on a curve editor's plot at (time, value), which adds a point there (for a plot whose range is the curve's [0, 1] padded by 8%). */
async function pressOnPlot(page: Page, editor: Locator, time: number, value: number): Promise<void> {
  const b = (await editor.boundingBox())!;
  const scale = b.width / 190;
  await page.mouse.click(b.x + (10 + time * 170) * scale, b.y + (10 + ((1.08 - value) / 1.16) * 96) * scale);
}

/** The pixel columns of a colour's blob on the canvas, with a margin. */
async function columnsOf(page: Page, colour: 'red' | 'blue'): Promise<[number, number]> {
  const blob = await findColour(page, colour);
  return [blob.minX - 15, blob.maxX + 15];
}

async function openDuckDash(page: Page): Promise<void> {
  await openApp(page);
  await page.getByRole('button', { name: 'Scene ▾' }).click();
  await page.getByRole('menuitem', { name: /Duck dash/ }).click();
  await expect(page.getByRole('textbox', { name: 'Scene name' })).toHaveValue('Duck dash (paper Figure 2 a–d)');
}

test('anticipation switched from Bend to Rotate by connecting a Rotate node: incomplete mid-way, then the duck turns instead of bending; a node drag is undone', async ({ page }) => {
  test.setTimeout(120_000);
  await openDuckDash(page);
  await setTime(page, 0);
  await waitForColour(page, 'yellow');
  const rest = await findColour(page, 'yellow');
  await setTime(page, 1.1);
  const bent = await findColour(page, 'yellow');

  await page.getByRole('button', { name: 'Node graph' }).click();
  const clip = page.getByRole('button', { name: 'Anticipation »' });
  await clip.click();
  // One cluster per track of the duck; the clip's cluster is the highlighted one.
  await expect(graph(page).getByText('4 clusters')).toBeVisible();
  const header = graph(page).locator('.cluster-header[data-track-id="duck-anticipation"]');
  await expect(header).toHaveClass(/highlighted/);
  await expect(header.getByTestId('graph-status')).toHaveText('Preset cluster');
  await expect(node(page, 'duck-anticipation', 'action', 'bend')).toContainText('Bend Deformation');

  await header.getByRole('button', { name: '+ Action node' }).click();
  await header.getByRole('menuitem', { name: 'Rotate' }).click();
  const rotate = node(page, 'duck-anticipation', 'action', 'rotate');
  await expect(rotate).toContainText('Not running');
  await expect(header.getByTestId('graph-status')).toHaveText('Own graph');

  // Rotate → Effect: it replaces Bend's edge (one Action per Effect); nothing feeds Rotate yet.
  await dragBetween(page, handle(rotate, 'source'), handle(node(page, 'duck-anticipation', 'effect'), 'target'));
  await expect(node(page, 'duck-anticipation', 'effect')).toContainText('Incomplete: no Animation node is connected to the Action node');
  await expect(clip).toHaveClass(/inactive/);
  await expect(page.getByRole('note')).toContainText("Its node graph's cluster is incomplete");
  // A progress output does not connect to the Effect's action input: the drag is refused.
  // This cluster's edges, Animation → Bend and Rotate → Effect (React Flow draws an edge once it
  // has measured its nodes, so they are waited for, not counted at once).
  const clusterEdges = graph(page).locator('.react-flow__edge[data-id^="duck-anticipation|"]');
  const edgesBefore = 2;
  await expect(clusterEdges).toHaveCount(edgesBefore);
  await dragBetween(page, handle(node(page, 'duck-anticipation', 'animation'), 'source'), handle(node(page, 'duck-anticipation', 'effect'), 'target'));
  await expect(clusterEdges).toHaveCount(edgesBefore);

  await dragBetween(page, handle(node(page, 'duck-anticipation', 'animation'), 'source'), handle(rotate, 'target'));
  await expect(node(page, 'duck-anticipation', 'effect')).not.toContainText('Incomplete');
  await expect(clip).not.toHaveClass(/inactive/);
  const inspector = page.getByRole('complementary', { name: 'Inspector' });
  await expect(inspector.getByText('Anticipation (Rotate) parameters')).toBeVisible();
  await expect(inspector.getByLabel('End Rotation Y')).toHaveValue('-30');
  await expect(inspector.getByLabel('Start', { exact: true })).toHaveValue('0.2');
  await expect(inspector.getByLabel('Duration', { exact: true })).toHaveValue('1.1');

  // On the canvas: turned about its vertical axis, not bent back (its mass no longer shifts left).
  await setTime(page, 1.1);
  const turned = await findColour(page, 'yellow');
  expect(bent.x).toBeLessThan(rest.x - 2);
  expect(Math.abs(turned.x - rest.x)).toBeLessThan(Math.abs(bent.x - rest.x));
  expect(Math.abs(turned.count - rest.count) + Math.abs(turned.maxX - turned.minX - (rest.maxX - rest.minX))).toBeGreaterThan(3);

  // A node drag is one undo step.
  const title = rotate.locator('.node-title');
  const before = await rotate.boundingBox();
  const grip = (await title.boundingBox())!;
  await page.mouse.move(grip.x + 20, grip.y + 6);
  await page.mouse.down();
  await page.mouse.move(grip.x + 80, grip.y + 46, { steps: 8 });
  await page.mouse.up();
  const after = await rotate.boundingBox();
  expect(after!.x - before!.x).toBeGreaterThan(20);
  await page.getByRole('button', { name: 'Undo' }).click();
  await expect.poll(async () => Math.round((await rotate.boundingBox())!.x)).toBe(Math.round(before!.x));
  await expect(inspector.getByText('Anticipation (Rotate) parameters')).toBeVisible();
});

test('the arc cluster shows its time input from the motion path’s Animation node (Figure 6)', async ({ page }) => {
  await openApp(page);
  await page.getByRole('button', { name: 'Node graph' }).click();
  await page.getByRole('button', { name: 'Arc »' }).click();
  await expect(graph(page).locator('.react-flow__edge.time-input')).toHaveCount(1);
  await expect(graph(page).getByText('time from Motion Path')).toBeVisible();
});

const twoStill = {
  format: 'sway-scene', version: 2, name: 'Two still',
  objects: [
    { id: 'ball', name: 'Ball', model: 'ball', position: [-1.4, 0.6, 0], color: '#e0483e' },
    { id: 'fish', name: 'Fish', model: 'fish', position: [1.4, 0.8, 0], color: '#3d8fd6' },
  ],
  tracks: [],
};

test('a custom "wing flap" (Bend Deformation, a wave-shaped curve, Figure 8e) made in three steps, named, dropped onto a second object: both deform', async ({ page }) => {
  test.setTimeout(150_000); // many gestures, on a software-rendered canvas
  await openApp(page);
  await openFile(page, 'two.json', JSON.stringify(twoStill));
  await page.getByRole('button', { name: 'Node graph' }).click();
  await page.locator('.outliner').getByRole('button', { name: /Ball/ }).first().click();
  await page.getByRole('button', { name: /^Bend:/ }).click(); // the library's Bend preset, at the playhead
  const ballClip = page.locator('[data-clip-id]').first();
  await expect(ballClip).toHaveAttribute('aria-pressed', 'true');
  await waitForColour(page, 'red');
  await waitForColour(page, 'blue');

  // (1) the Action node: Bend Deformation, as the preset made it. (2) the Effect's type: Custom.
  const effect = graph(page).locator('.react-flow__node').filter({ has: page.locator('[data-node-kind="effect"]') });
  await effect.getByLabel('Stylization Type').selectOption({ label: 'Custom' });
  await expect(graph(page).getByTestId('graph-status')).toHaveText('Custom stylization');
  // (3) the curve: its end brought down to 0, then a press on the plot adds a point where it is
  // pressed: up at one and three quarters, down at the middle — a wave, two flaps.
  const editor = graph(page).getByRole('img', { name: 'Animation curve editor' });
  const lineBefore = await ballClip.getByTestId('clip-curve-line').getAttribute('d');
  const plotBefore = await page.getByTestId('curve-path').getAttribute('d');
  /** Where (time, value) is drawn, for the plot's range while the curve stays within [0, 1]. */
  const at = async (t: number, v: number) => {
    const b = (await editor.boundingBox())!;
    const scale = b.width / 190;
    return { x: b.x + (10 + t * 170) * scale, y: b.y + (10 + ((1.08 - v) / 1.16) * 96) * scale };
  };
  const end = (await editor.locator('[data-point="1"]').boundingBox())!;
  await page.mouse.move(end.x + end.width / 2, end.y + end.height / 2);
  await page.mouse.down();
  const bottom = await at(1, 0);
  await page.mouse.move(bottom.x, bottom.y, { steps: 8 });
  await page.mouse.up();
  await expect(editor.locator('[data-point]')).toHaveCount(2);
  for (const [t, v] of [[0.25, 1], [0.75, 1], [0.5, 0]] as const) {
    const p = await at(t, v);
    await page.mouse.move(p.x, p.y);
    await page.mouse.down();
    await page.mouse.up();
  }
  await expect(editor.locator('[data-point]')).toHaveCount(5);
  // The clip's curve line in the timeline and the inspector's Animation Curve plot both follow.
  await expect.poll(() => ballClip.getByTestId('clip-curve-line').getAttribute('d')).not.toBe(lineBefore);
  await expect.poll(() => page.getByTestId('curve-path').getAttribute('d')).not.toBe(plotBefore);
  const header = graph(page).locator('.cluster-header').first();
  await header.getByRole('textbox', { name: 'Graph name' }).fill('Wing flap');
  await header.getByRole('textbox', { name: 'Graph name' }).press('Enter');
  await expect(ballClip).toContainText('Wing flap');

  // In the library under My stylizations; dragged onto the fish's row at the start.
  const card = page.getByRole('list', { name: 'My stylizations' }).getByRole('button', { name: /Wing flap/ });
  await expect(card).toContainText('Custom · Bend Deformation · on 1 track');
  const fishRow = page.locator('.tl-row.object-row[data-drop-row="fish"] .tl-lane');
  await card.scrollIntoViewIfNeeded(); // below the presets in the library
  const c = (await card.boundingBox())!;
  const lane = (await fishRow.boundingBox())!;
  await page.mouse.move(c.x + 20, c.y + 10);
  await page.mouse.down();
  await page.mouse.move(lane.x + 40, lane.y + lane.height / 2, { steps: 10 });
  await page.mouse.move(lane.x + 2, lane.y + lane.height / 2, { steps: 4 });
  await page.mouse.up();
  await expect(card).toContainText('on 2 tracks');
  await expect(graph(page).getByTestId('graph-status')).toHaveText('Shared by 2 tracks');

  // Both flap: bent at a quarter of the clip, at rest at its middle (the wave is down there).
  await setTime(page, 0);
  const ballRest = await findColour(page, 'red');
  const fishRest = await findColour(page, 'blue');
  await setTime(page, 8 / 30);
  const ballUp = await findColour(page, 'red');
  const fishUp = await findColour(page, 'blue');
  await setTime(page, 0.5);
  const ballMid = await findColour(page, 'red');
  const shift = (a: { x: number; y: number }, b: { x: number; y: number }) => Math.hypot(a.x - b.x, a.y - b.y);
  expect(shift(ballUp, ballRest)).toBeGreaterThan(2);
  expect(shift(fishUp, fishRest)).toBeGreaterThan(2);
  expect(shift(ballMid, ballRest)).toBeLessThan(shift(ballUp, ballRest) / 2);

  // Make unique splits a copy for the fish; undo puts the shared graph back.
  await page.locator('[data-clip-id]').nth(1).click();
  await expect(page.getByTestId('shared-graph')).toContainText('“Wing flap” is shared by 2 tracks');
  await graph(page).getByRole('button', { name: 'Make unique' }).click();
  await expect(graph(page).getByTestId('graph-status')).toHaveText('Custom stylization');
  await expect(page.getByRole('list', { name: 'My stylizations' }).getByRole('button')).toHaveCount(2);
  await page.keyboard.press('Control+z');
  await expect(graph(page).getByTestId('graph-status')).toHaveText('Shared by 2 tracks');
});

test('selecting a group’s row shows the group’s clusters, as selecting an object’s row shows the object’s', async ({ page }) => {
  await openApp(page);
  const objects = page.getByRole('complementary', { name: 'Objects' });
  await objects.getByRole('button', { name: /^Ball/ }).click();
  await objects.getByRole('button', { name: /^Fish/ }).click({ modifiers: ['Shift'] });
  await page.getByRole('button', { name: 'Group', exact: true }).click();
  await page.getByRole('button', { name: 'Add clip to Group 1' }).click();
  await page.getByRole('menuitem', { name: 'Scale' }).click();
  await page.getByRole('button', { name: 'Node graph' }).click();

  const rowName = (name: string) => page.locator('.row-name', { hasText: new RegExp(`^${name}$`) });
  await rowName('Ball').click();
  await expect(graph(page).getByRole('heading')).toHaveText('Node graph — Ball');
  const groupRow = page.locator('.row-header').filter({ has: rowName('Group 1') });
  await expect(groupRow).not.toHaveClass(/selected/);

  await rowName('Group 1').click();
  await expect(graph(page).getByRole('heading')).toHaveText('Node graph — Group 1');
  await expect(groupRow).toHaveClass(/selected/);
  await expect(graph(page).getByText('1 cluster', { exact: true })).toBeVisible();
  await expect(graph(page).locator('.cluster-header')).toHaveCount(1);
  await expect(graph(page).locator('.cluster-header .cluster-title')).toHaveText('Scale — Group 1');
  await expect(page.getByTestId('selection')).toHaveText('Selected: group Group 1');
  // Its cluster's nodes are drawn: Animation → Scale → Effect.
  await expect(graph(page).locator('[data-node-kind="action"][data-action="scale"]')).toBeVisible();

  // Selecting an object again leaves the group.
  await rowName('Fish').click();
  await expect(graph(page).getByRole('heading')).toHaveText('Node graph — Fish');
  await expect(groupRow).not.toHaveClass(/selected/);
});

test('an edge selected and deleted with the keyboard leaves its cluster incomplete and its clips inactive, saying why; undo restores it', async ({ page }) => {
  test.setTimeout(120_000);
  await openApp(page);
  await page.getByRole('button', { name: 'Node graph' }).click();
  const clip = page.getByRole('button', { name: 'Bend »' });
  await clip.click();
  await setTime(page, 0.8); // inside the fish's first Bend clip
  await waitForColour(page, 'blue');
  await captureFrame(page, 'bent');
  const fishColumns = await columnsOf(page, 'blue');

  // The edge from the Bend node into the Effect node: clicked, then Delete.
  const effect = node(page, 'fish-bend', 'effect');
  const intoEffect = graph(page).locator(`.react-flow__edge[aria-label$=" to ${await effect.getAttribute('data-id')}"]`);
  await expect(intoEffect).toHaveCount(1);
  await expect(page.locator('.contact-marker.stale')).toHaveCount(0);
  await settledBox(page, intoEffect);
  await intoEffect.click();
  await expect(intoEffect).toHaveClass(/selected/);
  await page.keyboard.press('Delete');
  await expect(intoEffect).toHaveCount(0);
  await expect(effect).toContainText('Incomplete: no Action node is connected to the Effect node');
  await expect(graph(page).getByText('· 1 incomplete')).toBeVisible();
  // Both clips of the track stay (Delete removed the edge, not the selected clips), drawn inactive with the reason.
  for (const name of ['Bend »', 'Bend «']) {
    const c = page.getByRole('button', { name });
    await expect(c).toHaveClass(/inactive/);
    await expect(c).toHaveAttribute('title', /inactive: Its node graph's cluster is incomplete: no Action node is connected to the Effect node/);
  }
  await expect(page.getByRole('note')).toContainText("Its node graph's cluster is incomplete");
  // On the canvas the fish no longer bends there.
  await setTime(page, 0.8);
  await captureFrame(page, 'cut');
  expect((await changedRegion(page, 'bent', 'cut', ...fishColumns)).count).toBeGreaterThan(100);

  await page.getByRole('button', { name: 'Undo' }).click();
  await expect(intoEffect).toHaveCount(1);
  await expect(effect).not.toContainText('Incomplete');
  await expect(clip).not.toHaveClass(/inactive/);
  await setTime(page, 0.8);
  await captureFrame(page, 'restored');
  expect((await changedRegion(page, 'bent', 'restored', ...fishColumns)).count).toBeLessThan(20);

  // Backspace does it too: the edge from the Animation node into the Bend node.
  const bendNode = node(page, 'fish-bend', 'action', 'bend');
  const intoBend = graph(page).locator(`.react-flow__edge[aria-label$=" to ${await bendNode.getAttribute('data-id')}"]`);
  await expect(page.locator('.contact-marker.stale')).toHaveCount(0);
  await settledBox(page, intoBend);
  await intoBend.click();
  await expect(intoBend).toHaveClass(/selected/);
  await page.keyboard.press('Backspace');
  await expect(effect).toContainText('Incomplete: no Animation node is connected to the Action node');
  await expect(clip).toHaveClass(/inactive/);
  await page.getByRole('button', { name: 'Undo' }).click();
  await expect(effect).not.toContainText('Incomplete');
  await expect(clip).not.toHaveClass(/inactive/);
});

test('“Use graph…” runs one object’s graph on another: both say “Shared by 2 tracks” and one edit moves both; “Make unique” splits them', async ({ page }) => {
  test.setTimeout(150_000);
  await openApp(page);
  await page.getByRole('button', { name: 'Node graph' }).click();
  const fishClip = page.locator('.tl-group.object-group').filter({ has: page.locator('.row-name', { hasText: /^Fish$/ }) }).getByRole('button', { name: 'Bend »' });
  const ballRow = page.locator('.tl-group.object-group').filter({ has: page.locator('.row-name', { hasText: /^Ball$/ }) });
  const status = graph(page).locator('.cluster-header.highlighted').getByTestId('graph-status');

  // The fish's Bend track gets a graph of its own: a point added on its curve, where the curve is.
  await fishClip.click();
  await expect(status).toHaveText('Preset cluster');
  await pressOnPlot(page, await highlightedCurveEditor(page), 0.5, 0.5);
  await expect(status).toHaveText('Own graph');

  // The ball gets a Bend clip at 0 s, and its cluster runs the fish's graph.
  await setTime(page, 0);
  await page.getByRole('button', { name: 'Add clip to Ball' }).click();
  await page.getByRole('menuitem', { name: 'Bend' }).click();
  const ballClip = ballRow.getByRole('button', { name: 'Bend »' });
  await expect(ballClip).toHaveAttribute('aria-pressed', 'true');
  await expect(status).toHaveText('Preset cluster');
  await graph(page).locator('.cluster-header.highlighted').getByLabel('Use the graph of').selectOption({ label: 'Bend (1 tracks)' });
  await expect(status).toHaveText('Shared by 2 tracks');
  await fishClip.click();
  await expect(status).toHaveText('Shared by 2 tracks');
  await expect(page.getByTestId('shared-graph')).toContainText('is shared by 2 tracks');

  // One edit of the shared curve (a point high up early on) changes both clips' curve lines and both objects on the canvas.
  await expect(page.locator('.contact-marker.stale')).toHaveCount(0);
  await setTime(page, 0.8); // 30% into the fish's clip
  await captureFrame(page, 'fish-before');
  const fishColumns = await columnsOf(page, 'blue');
  await setTime(page, 0.3); // 30% into the ball's
  await captureFrame(page, 'ball-before');
  const ballColumns = await columnsOf(page, 'red');
  const fishLine = await fishClip.getByTestId('clip-curve-line').getAttribute('d');
  const ballLine = await ballClip.getByTestId('clip-curve-line').getAttribute('d');
  await pressOnPlot(page, await highlightedCurveEditor(page), 0.25, 0.95);
  await expect.poll(() => fishClip.getByTestId('clip-curve-line').getAttribute('d')).not.toBe(fishLine);
  await expect.poll(() => ballClip.getByTestId('clip-curve-line').getAttribute('d')).not.toBe(ballLine);
  await setTime(page, 0.8);
  await captureFrame(page, 'fish-after');
  await setTime(page, 0.3);
  await captureFrame(page, 'ball-after');
  expect((await changedRegion(page, 'fish-before', 'fish-after', ...fishColumns)).count).toBeGreaterThan(250);
  expect((await changedRegion(page, 'ball-before', 'ball-after', ...ballColumns)).count).toBeGreaterThan(500);

  // Make unique: the ball gets a copy; an edit of it leaves the fish's curve as it was.
  await ballClip.click();
  await graph(page).locator('.cluster-header.highlighted').getByRole('button', { name: 'Make unique' }).click();
  await expect(status).toHaveText('Own graph');
  const fishShared = await fishClip.getByTestId('clip-curve-line').getAttribute('d');
  const ballShared = await ballClip.getByTestId('clip-curve-line').getAttribute('d');
  await pressOnPlot(page, await highlightedCurveEditor(page), 0.75, 0.1);
  await expect.poll(() => ballClip.getByTestId('clip-curve-line').getAttribute('d')).not.toBe(ballShared);
  await expect(fishClip.getByTestId('clip-curve-line')).toHaveAttribute('d', fishShared!);
  await fishClip.click();
  await expect(status).toHaveText('Own graph');
});

test('the staging cluster shows its Motion Trail node; with the Effect set to Custom the trail still runs, drawn by the curve', async ({ page }) => {
  test.setTimeout(120_000);
  await openDuckDash(page);
  const trailed = await trailBehindDuck(page, 2.2);
  const behind = async () => (await trailed()).count;

  await page.getByRole('button', { name: 'Node graph' }).click();
  const clip = page.getByRole('button', { name: 'Staging »' });
  await clip.click();
  const trail = node(page, 'duck-staging', 'action', 'trail');
  await expect(trail).toContainText('Motion Trail');
  for (const input of ['progress', 'Staging Factor', 'Trail Color', 'Trail Transparency', 'Trail Texture']) await expect(trail.getByRole('listitem').filter({ hasText: input })).toHaveCount(1);
  await expect(trail).not.toContainText('Not running');
  // Its time comes from the motion path's Animation node (Figure 6).
  await expect(graph(page).locator('.react-flow__edge.time-input[data-id="time|duck-staging"]')).toHaveCount(1);

  await node(page, 'duck-staging', 'effect').getByLabel('Stylization Type').selectOption({ label: 'Custom' });
  const header = graph(page).locator('.cluster-header[data-track-id="duck-staging"]');
  await expect(header.getByTestId('graph-status')).toHaveText('Custom stylization');
  await expect(node(page, 'duck-staging', 'effect')).not.toContainText('Incomplete');
  await expect(clip).not.toHaveClass(/inactive/);
  await expect(page.getByRole('complementary', { name: 'Inspector' }).getByText('Custom (Motion Trail) parameters')).toBeVisible();
  expect(await behind()).toBeGreaterThan(500);

  // The curve draws the trail: its end brought down to 0, the curve is flat at 0 and the trail is gone.
  await expect(page.locator('.contact-marker.stale')).toHaveCount(0);
  const editor = await highlightedCurveEditor(page);
  const end = (await editor.locator('[data-point="1"]').boundingBox())!;
  const plot = (await editor.boundingBox())!;
  await page.mouse.move(end.x + end.width / 2, end.y + end.height / 2);
  await page.mouse.down();
  await page.mouse.move(end.x + end.width / 2, plot.y + (10 + (1.08 / 1.16) * 96) * (plot.width / 190), { steps: 8 });
  await page.mouse.up();
  await expect.poll(behind).toBeLessThan(50);
});
