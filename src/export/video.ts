// Export ▾ → Video: the offscreen frames encoded by the browser (WebCodecs) and written into an
// MP4 (H.264) or WebM (VP9) by mediabunny. Each frame's timestamp is n / fps, so the video's
// timing is the scene's whatever the machine's speed.
import { BufferTarget, CanvasSource, Mp4OutputFormat, Output, QUALITY_HIGH, WebMOutputFormat, canEncodeVideo } from 'mediabunny';
import type { SceneDoc } from '../engine/schema';
import { drawFrames, type ExportHooks, type FrameExportOptions } from './frame-loop';

export type VideoFormat = 'mp4' | 'webm';

const CODEC = { mp4: 'avc', webm: 'vp9' } as const;
export const VIDEO_MIME = { mp4: 'video/mp4', webm: 'video/webm' } as const;

export interface VideoOptions extends FrameExportOptions {
  format: VideoFormat;
}

/** Which formats this browser can encode at this size; a transparent background needs WebM's alpha. */
export async function encodableVideoFormats(width: number, height: number, transparent: boolean): Promise<VideoFormat[]> {
  if (typeof VideoEncoder === 'undefined') return [];
  const formats: VideoFormat[] = [];
  for (const format of ['mp4', 'webm'] as const) {
    if (transparent && format === 'mp4') continue;
    const ok = await canEncodeVideo(CODEC[format], { width, height, quality: QUALITY_HIGH, ...(transparent ? { alpha: 'keep' as const } : {}) }).catch(() => false);
    if (ok) formats.push(format);
  }
  return formats;
}

export async function exportVideo(doc: SceneDoc, options: VideoOptions, hooks: ExportHooks = {}): Promise<Blob> {
  const { format } = options;
  const transparent = options.background.kind === 'transparent';
  const output = new Output({
    format: format === 'mp4' ? new Mp4OutputFormat({ fastStart: 'in-memory' }) : new WebMOutputFormat(),
    target: new BufferTarget(),
  });
  let source: CanvasSource | null = null;
  const frameSeconds = 1 / options.range.fps;
  try {
    await drawFrames(doc, options, hooks, async (n, canvas) => {
      if (!source) {
        source = new CanvasSource(canvas, { codec: CODEC[format], quality: QUALITY_HIGH, alpha: transparent ? 'keep' : 'discard' });
        output.addVideoTrack(source, { frameRate: options.range.fps });
        await output.start();
      }
      await source.add(n * frameSeconds, frameSeconds);
    });
    await output.finalize();
  } catch (error) {
    if (output.state !== 'finalized' && output.state !== 'canceled') await output.cancel().catch(() => {});
    throw error;
  }
  return new Blob([(output.target as BufferTarget).buffer!], { type: VIDEO_MIME[format] });
}
