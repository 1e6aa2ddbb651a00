// Document format migrations, as a checked list (after tldraw): a document records its version,
// and every later format change appends one migration from N to N + 1 plus a fixture of the old
// format in tests/unit/fixtures. Version 1 is the first format.
import { SCENE_VERSION } from '../engine/schema';
import { addGraphHandles } from './migrate-graph-handles';

export type RawDoc = Record<string, unknown>;

export interface Migration {
  /** The version this migration upgrades from; it produces `from + 1`. */
  from: number;
  describe: string;
  up(doc: RawDoc): RawDoc;
}

export const MIGRATIONS: readonly Migration[] = [
  { from: 1, describe: 'typed handles on graph edges; Custom tracks', up: addGraphHandles },
];

/** Throws when the list cannot take every version from 1 to `current`; run at module load. */
export function checkMigrations(list: readonly Migration[], current: number): void {
  if (list.length !== current - 1) {
    throw new Error(`migrations: expected ${current - 1} migrations to reach version ${current}, found ${list.length}`);
  }
  list.forEach((migration, index) => {
    if (migration.from !== index + 1) {
      throw new Error(`migrations[${index}]: expected to upgrade from version ${index + 1}, upgrades from ${migration.from}`);
    }
  });
}

checkMigrations(MIGRATIONS, SCENE_VERSION);

export type MigrationResult = { ok: true; doc: RawDoc } | { ok: false; error: string };

/** Brings a raw document of any known version up to `current`; never throws. */
export function migrate(doc: RawDoc, list: readonly Migration[] = MIGRATIONS, current = SCENE_VERSION): MigrationResult {
  const version = doc.version;
  if (typeof version !== 'number' || !Number.isInteger(version) || version < 1) {
    return { ok: false, error: `version: expected a whole number from 1 to ${current}, got ${typeof version === 'number' ? String(version) : (JSON.stringify(version) ?? 'nothing')}` };
  }
  if (version > current) {
    return { ok: false, error: `version: this document is version ${version}, made by a newer Sway; this one reads up to version ${current}` };
  }
  let upgraded = doc;
  for (let from = version; from < current; from++) {
    const migration = list[from - 1];
    if (!migration) return { ok: false, error: `version: no migration from version ${from}` };
    try {
      upgraded = { ...migration.up(upgraded), version: from + 1 };
    } catch (error) {
      return { ok: false, error: `version: upgrading from version ${from} (${migration.describe}) failed: ${String(error)}` };
    }
  }
  return { ok: true, doc: upgraded };
}
