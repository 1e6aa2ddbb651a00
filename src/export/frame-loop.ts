// The loop every frame export runs: build the offscreen render, draw frame after frame at its
// exact time, hand each to the format's writer, report progress, and stop cleanly on Cancel.
import type { SceneDoc } from '../engine/schema';
import { loadCustomModel } from '../render/custom-models';
import { SceneRenderer, type Background } from '../render/scene-renderer';
import type { CameraView } from '../render/stage';
import { ExportCancelled, frameCount, frameTime, yieldToPage, type ExportProgress, type FrameRange } from './frames';

export interface FrameExportOptions {
  width: number;
  height: number;
  range: FrameRange;
  background: Background;
  camera: CameraView;
}

export interface ExportHooks {
  onProgress?: (progress: ExportProgress) => void;
  signal?: AbortSignal;
}

/** Draws each frame of the range and calls `write(n, canvas)` after it; returns the frame count. */
export async function drawFrames(
  doc: SceneDoc,
  options: FrameExportOptions,
  hooks: ExportHooks,
  write: (n: number, canvas: HTMLCanvasElement) => Promise<void> | void,
): Promise<number> {
  const renderer = await SceneRenderer.create(doc, { ...options, customModel: loadCustomModel });
  const total = frameCount(options.range);
  const began = performance.now();
  try {
    for (let n = 0; n < total; n++) {
      if (hooks.signal?.aborted) throw new ExportCancelled();
      renderer.renderAt(frameTime(options.range, n));
      await write(n, renderer.canvas);
      hooks.onProgress?.({ done: n + 1, total, elapsedMs: performance.now() - began });
      await yieldToPage();
    }
  } finally {
    renderer.dispose();
  }
  return total;
}
