// One tab edits an autosaved scene at a time: a Web Lock per scene record. A second tab on the same
// scene finds the lock taken and asks the user; taking it over (steal) tells the first tab, whose
// held lock is aborted, so it stops saving instead of silently overwriting.
export type LockOutcome = 'held' | 'taken-elsewhere' | 'unsupported';

const lockName = (sceneId: string) => `sway-scene:${sceneId}`;

export class TabLock {
  private release: (() => void) | null = null;
  private sceneId: string | null = null;

  constructor(private readonly onLost: (sceneId: string) => void) {}

  get current(): string | null {
    return this.release ? this.sceneId : null;
  }

  /** Tries to hold the scene's lock; with `steal`, takes it from the tab that has it. */
  acquire(sceneId: string, steal = false): Promise<LockOutcome> {
    this.drop();
    const locks = typeof navigator !== 'undefined' ? navigator.locks : undefined;
    if (!locks) return Promise.resolve('unsupported');
    this.sceneId = sceneId;
    return new Promise<LockOutcome>((resolve) => {
      const options: LockOptions = steal ? { steal: true } : { ifAvailable: true };
      locks
        .request(lockName(sceneId), options, (lock) => {
          if (!lock) {
            resolve('taken-elsewhere');
            return undefined;
          }
          resolve('held');
          return new Promise<void>((release) => (this.release = release));
        })
        .catch(() => {
          // Aborted: another tab stole the lock.
          if (this.sceneId === sceneId && this.release) {
            this.release = null;
            this.onLost(sceneId);
          }
        });
    });
  }

  drop(): void {
    const release = this.release;
    this.release = null;
    release?.();
  }
}

/**
 * Runs `work` holding scene `sceneId`'s lock for its duration (renaming or deleting a scene no tab
 * has open); answers 'open-elsewhere' without running it when a tab has that scene open.
 */
export async function withSceneLock<T>(sceneId: string, work: () => Promise<T>): Promise<T | 'open-elsewhere'> {
  const locks = typeof navigator !== 'undefined' ? navigator.locks : undefined;
  if (!locks) return work();
  return locks.request(lockName(sceneId), { ifAvailable: true }, (lock) => (lock ? work() : ('open-elsewhere' as const)));
}
