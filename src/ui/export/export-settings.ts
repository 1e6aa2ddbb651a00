// What an export dialog asks for, and the rules its fields must meet: pure, so the dialog shows
// each problem beside its field and the Export button stays off until there is none.
import type { SceneDoc } from '../../engine/schema';
import type { FrameRange } from '../../export/frames';
import type { Background } from '../../render/scene-renderer';

export type ExportKind = 'video' | 'gif' | 'png' | 'gltf' | 'embed';

export interface SizePreset {
  label: string;
  width: number;
  height: number;
}

export const VIDEO_SIZES: readonly SizePreset[] = [
  { label: '480p', width: 854, height: 480 },
  { label: '720p', width: 1280, height: 720 },
  { label: '1080p', width: 1920, height: 1080 },
  { label: 'Square 1080', width: 1080, height: 1080 },
  { label: 'Vertical 1080', width: 1080, height: 1920 },
];

/** GIFs for chats and slides: small, and at frame rates whose delays are whole hundredths of a second. */
export const GIF_SIZES: readonly SizePreset[] = [
  { label: '320 px', width: 320, height: 180 },
  { label: '480 px', width: 480, height: 270 },
  { label: '640 px', width: 640, height: 360 },
  { label: 'Square 480', width: 480, height: 480 },
];
export const GIF_FRAME_RATES = [10, 15, 20, 25] as const;

export const MAX_SIDE = 3840;
export const MIN_SIDE = 16;
export const MAX_FPS = 60;
export const MAX_GIF_FPS = 50;

export type BackgroundChoice = 'stage' | 'color' | 'transparent';

export interface FrameSettings {
  /** A preset's label, or 'custom'. */
  size: string;
  width: number;
  height: number;
  fps: number;
  wholeScene: boolean;
  start: number;
  end: number;
  background: BackgroundChoice;
  color: string;
}

export function defaultFrameSettings(doc: SceneDoc, kind: ExportKind): FrameSettings {
  const preset = kind === 'gif' ? GIF_SIZES[1]! : VIDEO_SIZES[1]!;
  const fps = kind === 'gif' ? 20 : doc.settings.fps;
  return { size: preset.label, width: preset.width, height: preset.height, fps, wholeScene: true, start: 0, end: doc.settings.duration, background: 'stage', color: '#ffffff' };
}

export type FieldProblems = Partial<Record<'width' | 'height' | 'fps' | 'start' | 'end', string>>;

/** Each field's problem in words; an empty object when the export can run. */
export function frameProblems(settings: FrameSettings, doc: SceneDoc, kind: ExportKind): FieldProblems {
  const problems: FieldProblems = {};
  const side = (value: number) => {
    if (!Number.isInteger(value)) return 'must be a whole number of pixels';
    if (value < MIN_SIDE || value > MAX_SIDE) return `must be ${MIN_SIDE}–${MAX_SIDE} px`;
    // H.264 and VP9 encode whole 2×2 blocks of colour.
    if (kind === 'video' && value % 2 === 1) return 'must be even for video';
    return undefined;
  };
  const width = side(settings.width);
  const height = side(settings.height);
  if (width) problems.width = `Width ${width}`;
  if (height) problems.height = `Height ${height}`;
  // A GIF's delays are hundredths of a second, and browsers slow down delays under 20 ms.
  const maxFps = kind === 'gif' ? MAX_GIF_FPS : MAX_FPS;
  if (!Number.isFinite(settings.fps) || settings.fps < 1 || settings.fps > maxFps) problems.fps = `Frame rate must be 1–${maxFps} fps`;
  if (!settings.wholeScene) {
    const duration = doc.settings.duration;
    if (!Number.isFinite(settings.start) || settings.start < 0 || settings.start >= duration) problems.start = `From must be 0 – ${duration} s, before the scene's end`;
    if (!Number.isFinite(settings.end) || settings.end > duration) problems.end = `To must be at most the scene's end, ${duration} s`;
    // (0.8 − 0.77 is a hair under 1 / 30: compare in frames, with room for the rounding.)
    else if (!problems.start && (settings.end - settings.start) * settings.fps < 1 - 1e-6) problems.end = 'To must be at least one frame after From';
  }
  return problems;
}

export function rangeOf(settings: FrameSettings, doc: SceneDoc): FrameRange {
  return settings.wholeScene ? { start: 0, end: doc.settings.duration, fps: settings.fps } : { start: settings.start, end: settings.end, fps: settings.fps };
}

export function backgroundOf(settings: FrameSettings): Background {
  if (settings.background === 'color') return { kind: 'color', color: settings.color };
  return { kind: settings.background };
}

/** "1.4 MB", "820 KB". */
export function formatBytes(bytes: number): string {
  if (bytes >= 1048576) return `${(bytes / 1048576).toFixed(1)} MB`;
  return `${Math.max(1, Math.round(bytes / 1024))} KB`;
}
