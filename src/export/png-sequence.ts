// Export ▾ → PNG sequence: every frame as a lossless PNG (with alpha when the background is
// transparent), zipped with fflate. PNGs are compressed already, so the zip only stores them.
import { zipSync, type Zippable } from 'fflate';
import type { SceneDoc } from '../engine/schema';
import { drawFrames, type ExportHooks, type FrameExportOptions } from './frame-loop';

/** frame-0001.png …: numbered from 1, padded so the files sort in order. */
export function pngFrameName(stem: string, n: number, total: number): string {
  return `${stem}/${stem}-${String(n + 1).padStart(Math.max(4, String(total).length), '0')}.png`;
}

export async function exportPngSequence(doc: SceneDoc, stem: string, options: FrameExportOptions, hooks: ExportHooks = {}): Promise<Blob> {
  const frames: Uint8Array[] = [];
  await drawFrames(doc, options, hooks, async (n, canvas) => {
    const blob = await new Promise<Blob | null>((resolve) => canvas.toBlob(resolve, 'image/png'));
    if (!blob) throw new Error('the browser could not encode a frame as PNG (out of memory?)');
    frames[n] = new Uint8Array(await blob.arrayBuffer());
  });
  const named: Zippable = {};
  frames.forEach((bytes, n) => (named[pngFrameName(stem, n, frames.length)] = [bytes, { level: 0 }]));
  return new Blob([zipSync(named) as Uint8Array<ArrayBuffer>], { type: 'application/zip' });
}
