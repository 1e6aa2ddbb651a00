// Never lose a scene: switching scenes (Recent, a demo, a file, a link, New scene) and reloading,
// two tabs on one scene, and a damaged or foreign store. What the page shows is checked as a person
// sees it; what is stored is read from IndexedDB as the oracle that nothing was lost or overwritten.
import { expect, test, type Page } from '@playwright/test';
import { strToU8, zlibSync } from 'fflate';
import demo from '../../src/io/demo-scene.json' with { type: 'json' };
import { openFile } from './canvas';

const objects = (page: Page) => page.getByRole('complementary', { name: 'Objects' });
const sceneName = (page: Page) => page.getByRole('textbox', { name: 'Scene name' });
const sceneMenu = (page: Page) => page.getByRole('menu', { name: 'Scene' });
const notices = (page: Page) => page.getByRole('alert', { name: 'About your saved work' });

/** Opens the app and waits until it has picked its first scene (a scene without the red ball too). */
async function openPlain(page: Page, path = '/'): Promise<void> {
  await page.goto(path);
  await waitReady(page);
}

async function waitReady(page: Page): Promise<void> {
  await page.waitForFunction(() => document.querySelector('.viewport canvas') !== null && performance.getEntriesByName('sway:scene-ready').length > 0);
}

async function reload(page: Page): Promise<void> {
  await page.reload();
  await waitReady(page);
}

async function rename(page: Page, name: string): Promise<void> {
  const field = sceneName(page);
  await field.click();
  await field.fill(name);
  await field.press('Enter');
  await expect(field).toHaveValue(name);
}

async function newSceneWith(page: Page, model: string, name: string): Promise<void> {
  await page.getByRole('button', { name: 'Scene ▾' }).click();
  await page.getByRole('menuitem', { name: 'New scene' }).click();
  await expect(sceneName(page)).toHaveValue('Untitled');
  await objects(page).getByRole('button', { name: 'Add ▾' }).click();
  await page.getByRole('menuitem', { name: model, exact: true }).click();
  await rename(page, name);
}

const escaped = (text: string) => text.replace(/[.*+?^${}()|[\]\\]/g, '\\$&');

async function openRecentScene(page: Page, name: string): Promise<void> {
  await page.getByRole('button', { name: 'Scene ▾' }).click();
  await sceneMenu(page).getByRole('menuitem', { name: new RegExp(`^${escaped(name)} \\d+ object`) }).click();
  await expect(sceneName(page)).toHaveValue(name);
}

/** The names the Recent-scenes list shows, in its order. */
async function recentNames(page: Page): Promise<string[]> {
  await page.getByRole('button', { name: 'Scene ▾' }).click();
  await expect(sceneMenu(page)).toBeVisible();
  const names = await sceneMenu(page).locator('.recent-row .recent-name:not(.deleted)').allTextContents();
  await page.keyboard.press('Escape');
  return names;
}

interface Stored {
  name: string;
  objects: string[];
}

/** Every scene record in the browser's `db` database, as its name and its objects' names, by name. */
async function storedScenes(page: Page, db = 'sway'): Promise<Stored[]> {
  return page.evaluate(
    (name) =>
      new Promise<Stored[]>((resolve, reject) => {
        const request = indexedDB.open(name);
        request.onerror = () => reject(request.error);
        request.onsuccess = () => {
          const database = request.result;
          if (!database.objectStoreNames.contains('scenes')) {
            database.close();
            return resolve([]);
          }
          const all = database.transaction('scenes').objectStore('scenes').getAll();
          all.onsuccess = () => {
            database.close();
            const scenes = (all.result as { text: string }[]).map(({ text }) => {
              const doc = JSON.parse(text) as { name: string; objects: { name: string }[] };
              return { name: doc.name, objects: doc.objects.map((o) => o.name) };
            });
            resolve(scenes.sort((a, b) => a.name.localeCompare(b.name)));
          };
        };
      }),
    db,
  );
}

const storedNames = async (page: Page, db?: string) => (await storedScenes(page, db)).map((s) => s.name);

const ballOnly = (name: string) => {
  const scene = structuredClone(demo) as Record<string, any>;
  scene.name = name;
  scene.objects = scene.objects.filter((o: { id: string }) => o.id !== 'fish');
  scene.tracks = scene.tracks.filter((t: { target: { id: string } }) => t.target.id !== 'fish');
  return JSON.stringify(scene);
};

test('opening a recent scene never overwrites another: Keep A and Keep B both survive, Undo and reload included', async ({ page }) => {
  await openPlain(page);
  await newSceneWith(page, 'Box', 'Keep A');
  await newSceneWith(page, 'Torus', 'Keep B');
  await expect.poll(() => storedNames(page)).toEqual(['Keep A', 'Keep B']);

  await openRecentScene(page, 'Keep A');
  await expect(objects(page).getByRole('button', { name: /^Box/ })).toHaveCount(1);
  await expect(objects(page).getByRole('button', { name: /^Torus/ })).toHaveCount(0);
  await expect(page.getByRole('button', { name: 'Undo' })).toBeEnabled();
  expect(await recentNames(page)).toEqual(['Keep B', 'Keep A']);
  expect(await storedScenes(page)).toEqual([
    { name: 'Keep A', objects: ['Floor', 'Box'] },
    { name: 'Keep B', objects: ['Floor', 'Torus'] },
  ]);

  // Opening was one undo step: Undo goes back to Keep B, with its torus.
  await page.getByRole('button', { name: 'Undo' }).click();
  await expect(page.getByText('Undo: open “Keep A”')).toBeVisible();
  await expect(sceneName(page)).toHaveValue('Keep B');
  await expect(objects(page).getByRole('button', { name: /^Torus/ })).toHaveCount(1);

  // A reload reopens the scene this tab had open; every scene keeps its own objects.
  await reload(page);
  await expect(sceneName(page)).toHaveValue('Keep B');
  await openRecentScene(page, 'Keep A');
  await expect(objects(page).getByRole('button', { name: /^Box/ })).toHaveCount(1);
  await reload(page);
  await expect(sceneName(page)).toHaveValue('Keep A');
  await expect(objects(page).getByRole('button', { name: /^Box/ })).toHaveCount(1);
  expect(await storedScenes(page)).toEqual([
    { name: 'Keep A', objects: ['Floor', 'Box'] },
    { name: 'Keep B', objects: ['Floor', 'Torus'] },
  ]);
});

test('a demo, a file, a link and New scene each open as a scene of their own, and each survives a reload', async ({ page }) => {
  await openPlain(page);
  await newSceneWith(page, 'Box', 'Mine');

  await page.getByRole('button', { name: 'Scene ▾' }).click();
  await page.getByRole('menuitem', { name: /^Duck dash/ }).click();
  await expect(sceneName(page)).toHaveValue('Duck dash (paper Figure 2 a–d)');
  await expect(page.getByRole('button', { name: 'Undo' })).toBeEnabled();
  await expect.poll(() => storedNames(page)).toContain('Duck dash (paper Figure 2 a–d)');
  await reload(page);
  await expect(sceneName(page)).toHaveValue('Duck dash (paper Figure 2 a–d)');

  await openFile(page, 'from-a-file.sway.json', ballOnly('From a file'));
  await expect(sceneName(page)).toHaveValue('From a file');
  await expect.poll(() => storedNames(page)).toContain('From a file');
  await reload(page);
  await expect(sceneName(page)).toHaveValue('From a file');

  const link = '#scene=' + Buffer.from(zlibSync(strToU8(ballOnly('From a link')))).toString('base64url');
  await page.evaluate((hash) => (location.hash = hash), link); // a link pasted into this tab
  await expect(sceneName(page)).toHaveValue('From a link');
  await expect.poll(() => storedNames(page)).toContain('From a link');
  await reload(page);
  await expect(sceneName(page)).toHaveValue('From a link');

  await page.getByRole('button', { name: 'Scene ▾' }).click();
  await page.getByRole('menuitem', { name: 'New scene' }).click();
  await expect(sceneName(page)).toHaveValue('Untitled');
  await expect.poll(() => storedNames(page)).toContain('Untitled');
  await reload(page);
  await expect(sceneName(page)).toHaveValue('Untitled');

  expect(await recentNames(page)).toEqual(['Untitled', 'From a link', 'From a file', 'Duck dash (paper Figure 2 a–d)', 'Mine']);
  expect((await storedScenes(page)).map((s) => `${s.name}: ${s.objects.join(', ')}`)).toEqual([
    'Duck dash (paper Figure 2 a–d): Floor, Duck',
    'From a file: Floor, Ball',
    'From a link: Floor, Ball',
    'Mine: Floor, Box',
    'Untitled: Floor',
  ]);
  await openRecentScene(page, 'Mine');
  await expect(objects(page).getByRole('button', { name: /^Box/ })).toHaveCount(1);
});

test('Recent scenes: rename, duplicate and delete an entry, and undo the delete', async ({ page }) => {
  await openPlain(page);
  await newSceneWith(page, 'Box', 'First');
  await newSceneWith(page, 'Cone', 'Second');
  await expect.poll(() => storedNames(page)).toEqual(['First', 'Second']);

  await page.getByRole('button', { name: 'Scene ▾' }).click();
  await expect(sceneMenu(page).getByRole('menuitem', { name: /^Second 2 objects · 0 clips · open now$/ })).toBeDisabled();
  await expect(sceneMenu(page).getByRole('menuitem', { name: 'Delete “Second”' })).toBeDisabled();
  await sceneMenu(page).getByRole('menuitem', { name: 'Rename “First”' }).click();
  const field = sceneMenu(page).getByRole('textbox', { name: 'New name for “First”' });
  await field.fill('First, renamed');
  await field.press('Enter');
  await expect(sceneMenu(page).getByRole('menuitem', { name: /^First, renamed 2 objects/ })).toBeVisible();
  await sceneMenu(page).getByRole('menuitem', { name: 'Duplicate “First, renamed”' }).click();
  await expect(page.getByText('Kept a copy, “First, renamed (copy)”, in Recent scenes.')).toBeVisible();
  await expect.poll(() => storedNames(page)).toEqual(['First, renamed', 'First, renamed (copy)', 'Second']);

  // The menu stays open: the copy is listed beside its scene.
  await expect(sceneMenu(page).getByRole('menuitem', { name: /^First, renamed \(copy\) 2 objects/ })).toBeVisible();
  await sceneMenu(page).getByRole('menuitem', { name: 'Delete “First, renamed”' }).click();
  await expect(page.getByRole('status').filter({ hasText: 'Deleted “First, renamed”.' })).toBeVisible();
  await expect.poll(() => storedNames(page)).toEqual(['First, renamed (copy)', 'Second']);
  await expect(sceneMenu(page).locator('.recent-row .recent-name:not(.deleted)')).toHaveText(['First, renamed (copy)', 'Second']);
  // Put back from the menu's "Deleted in this session".
  await sceneMenu(page).getByRole('menuitem', { name: 'Restore “First, renamed”' }).click();
  await expect.poll(() => storedNames(page)).toEqual(['First, renamed', 'First, renamed (copy)', 'Second']);
  await page.keyboard.press('Escape');
  await openRecentScene(page, 'First, renamed');
  await expect(objects(page).getByRole('button', { name: /^Box/ })).toHaveCount(1);
});

test('two tabs: “Edit it here instead” loads the newest save and never writes the stale copy over it', async ({ page: a, context }) => {
  await openPlain(a);
  await openFile(a, 'shared.sway.json', ballOnly('Shared'));
  await expect(sceneName(a)).toHaveValue('Shared');
  await rename(a, 'A1');
  await expect.poll(() => storedNames(a)).toEqual(['A1']);

  const b = await context.newPage();
  await openPlain(b);
  await expect(sceneName(b)).toHaveValue('A1');
  const warning = b.getByRole('alertdialog', { name: 'Scene open in another tab' });
  await expect(warning).toContainText('This scene is open in another tab.');

  await rename(a, 'A2');
  await expect.poll(() => storedNames(a)).toEqual(['A2']);
  await warning.getByRole('button', { name: 'Edit it here instead' }).click();
  await expect(sceneName(b)).toHaveValue('A2');
  await expect(a.getByRole('alertdialog')).toContainText('This scene is now being edited in another tab, so this tab stopped saving it.');
  await b.waitForTimeout(1000); // longer than the autosave's wait: B must not have written A1 back
  expect(await storedNames(a)).toEqual(['A2']);

  // A's edit after the takeover goes into a copy of its own, and A is told.
  await rename(a, 'A3');
  await expect(notices(a)).toContainText('“A2” is now being edited in another tab. This tab\'s unsaved changes were kept as a copy, “A3”, which it goes on saving.');
  await expect.poll(() => storedNames(a)).toEqual(['A2', 'A3']);

  await reload(b);
  await expect(sceneName(b)).toHaveValue('A2');
  await reload(a);
  await expect(sceneName(a)).toHaveValue('A3');
});

test('two tabs: “Keep working on a copy” keeps both, and each tab reloads its own scene', async ({ page: a, context }) => {
  await openPlain(a);
  await openFile(a, 'shared.sway.json', ballOnly('Shared'));
  await expect.poll(() => storedNames(a)).toEqual(['Shared']);

  const b = await context.newPage();
  await openPlain(b);
  await b.getByRole('alertdialog', { name: 'Scene open in another tab' }).getByRole('button', { name: 'Keep working on a copy' }).click();
  await expect(sceneName(b)).toHaveValue('Shared (copy)');
  await rename(b, 'B work');
  await rename(a, 'A work');
  await expect.poll(() => storedNames(a)).toEqual(['A work', 'B work']);

  await reload(a);
  await expect(sceneName(a)).toHaveValue('A work');
  await reload(b);
  await expect(sceneName(b)).toHaveValue('B work');
  await expect(a.getByRole('alertdialog', { name: 'Scene open in another tab' })).toHaveCount(0);
});

test('a damaged store: the app starts on the newest scene it can read, says what it could not, and keeps the rest aside', async ({ page }) => {
  const good = ballOnly('Good old scene');
  await page.addInitScript((goodText) => {
    if (sessionStorage.getItem('seeded')) return;
    sessionStorage.setItem('seeded', '1');
    // The database as the previous release (version 2) left it, damaged in every way a tester found.
    const request = indexedDB.open('sway', 2);
    request.onupgradeneeded = () => {
      const db = request.result;
      const scenes = db.createObjectStore('scenes', { keyPath: 'id' });
      const list = db.createObjectStore('scene-list', { keyPath: 'id' });
      db.createObjectStore('models', { keyPath: 'hash' });
      const now = Date.now();
      const put = (id: string, name: unknown, savedAt: number, text: unknown) => {
        scenes.put({ id, name, savedAt, text });
        list.put({ id, name, savedAt });
      };
      put('s-good', 'Good old scene', now - 60_000, goodText);
      put('s-corrupt', 'Corrupt', now - 1000, '{"format": "sway-scene", "objects": [');
      put('s-future', 'From the future', now + 365 * 86_400_000, 42);
      put('s-huge', 'Huge', now - 2000, `{"format":"sway-scene","name":"${'x'.repeat(30 * 1024 * 1024)}"}`);
      // A list entry whose name is not text (it crashed the Scene menu); its scene is sound.
      scenes.put({ id: 's-named', name: 'Named by its record', savedAt: now - 120_000, text: goodText.replace('Good old scene', 'Named by its record') });
      list.put({ id: 's-named', name: { type: 'span', props: {} }, savedAt: now - 120_000 });
    };
    request.onsuccess = () => request.result.close();
  }, good);
  const errors: string[] = [];
  page.on('pageerror', (error) => errors.push(error.message));
  await openPlain(page);

  await expect(sceneName(page)).toHaveValue('Good old scene');
  await expect(notices(page)).toContainText('The Recent-scenes entry of “Named by its record” was damaged (its name is an object');
  await expect(notices(page)).toContainText('Sway could not restore “From the future”: its document is number 42, not JSON text. The record is kept aside as it was, not overwritten');
  await expect(notices(page)).toContainText('Sway could not restore “Corrupt”: (document): is not valid JSON');
  await expect(notices(page)).toContainText('Sway could not restore “Huge”: its document is 30.0 MB, more than the 8 MB a scene may be.');
  expect(await recentNames(page)).toEqual(['Good old scene', 'Named by its record']);
  expect(errors).toEqual([]);

  // Nothing was lost: the damaged records are kept aside whole, and Save the records kept aside has them.
  const download = page.waitForEvent('download');
  await notices(page).getByRole('button', { name: 'Save the records kept aside' }).first().click();
  const file = await download;
  expect(file.suggestedFilename()).toBe('sway-records-kept-aside.json');
  const kept = JSON.parse(Buffer.concat(await (await file.createReadStream()).toArray()).toString('utf8')) as { id: string; record: { text: unknown } }[];
  expect(kept.map((k) => k.id).sort()).toEqual(['s-corrupt', 's-future', 's-huge']);
  expect(kept.find((k) => k.id === 's-huge')!.record.text).toHaveLength(30 * 1024 * 1024 + 33);

  // It goes on saving, and a reload comes back to the same scene without a word.
  await rename(page, 'Good old scene, edited');
  await expect.poll(() => storedNames(page)).toEqual(['Good old scene, edited', 'Named by its record']);
  await reload(page);
  await expect(sceneName(page)).toHaveValue('Good old scene, edited');
  await expect(notices(page)).toHaveCount(0);
});

test('a database left by a newer Sway is left alone; work made here is kept beside it and comes back', async ({ page }) => {
  await page.addInitScript(() => {
    if (sessionStorage.getItem('seeded')) return;
    sessionStorage.setItem('seeded', '1');
    const request = indexedDB.open('sway', 7);
    request.onupgradeneeded = () => request.result.createObjectStore('scenes-of-the-future', { keyPath: 'id' }).put({ id: 'x', kept: true });
    request.onsuccess = () => request.result.close();
  });
  await openPlain(page);
  await expect(notices(page)).toContainText('This browser holds scenes saved by a newer version of Sway (storage version 7), which this version cannot read. They are left untouched');
  await rename(page, 'Made in the older Sway');
  await expect.poll(() => storedNames(page, 'sway-alongside-newer')).toEqual(['Made in the older Sway']);
  await reload(page);
  await expect(sceneName(page)).toHaveValue('Made in the older Sway');
  const version = await page.evaluate(async () => (await indexedDB.databases()).find((d) => d.name === 'sway')?.version);
  expect(version).toBe(7);
});

test('storage that refuses to write is said once, with Save file, and the scene stays', async ({ page, context }) => {
  // A full quota, wherever the scene is written: the page, and the storage worker that writes scenes.
  const refuseWrites = `{
    const transaction = IDBDatabase.prototype.transaction;
    IDBDatabase.prototype.transaction = function (stores, mode, options) {
      const names = typeof stores === 'string' ? [stores] : [...stores];
      if (mode === 'readwrite' && names.includes('scenes') && names.includes('meta')) throw new DOMException('The quota has been exceeded.', 'QuotaExceededError');
      return transaction.call(this, stores, mode, options);
    };
  }`;
  await page.addInitScript(refuseWrites);
  await context.route(/storage\.worker-[\w-]+\.js$/, async (route) => {
    const response = await route.fetch();
    await route.fulfill({ response, body: `${refuseWrites}\n${await response.text()}` });
  });
  await openPlain(page);
  await rename(page, 'Not stored');
  await expect(notices(page)).toContainText('This browser is not keeping your work: its storage for this site is full. Save file keeps the scene');
  await rename(page, 'Still not stored');
  await page.waitForTimeout(1000);
  await expect(notices(page).locator('.storage-notice')).toHaveCount(1);
  await expect(sceneName(page)).toHaveValue('Still not stored');
  const download = page.waitForEvent('download');
  await notices(page).getByRole('button', { name: 'Save file' }).click();
  expect((await download).suggestedFilename()).toBe('Still not stored.sway.json');
});
