/** Runs `run` once `wait` ms after the last `schedule`; `flush` runs a pending one now. */
export function debounced(run: () => void, wait: number) {
  let timer: ReturnType<typeof setTimeout> | null = null;
  return {
    schedule() {
      if (timer) clearTimeout(timer);
      timer = setTimeout(() => {
        timer = null;
        run();
      }, wait);
    },
    flush() {
      if (!timer) return;
      clearTimeout(timer);
      timer = null;
      run();
    },
    cancel() {
      if (timer) clearTimeout(timer);
      timer = null;
    },
  };
}
