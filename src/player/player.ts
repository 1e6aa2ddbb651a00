// createPlayer: a Sway scene played in any page, without the editor (no React, no store). It draws
// with the same render module as the editor and the exports (src/render/), so its frame at t is
// their frame at t. Time is driven by requestAnimationFrame while playing and set exactly by seek;
// contact events come from the same sweep as the timeline's markers. Nothing throws into the host
// page: a failure becomes an `error` event with the editor's message.
import { contactMarkers, type ContactMarker } from '../engine/collision/sweep';
import type { SceneDoc, Vec3 } from '../engine/schema';
import { SceneRenderer, type Background } from '../render/scene-renderer';
import { cameraViewOf } from '../render/stage';
import { VisitorOrbit } from './visitor-orbit';
import { loadScene, type SceneSource } from './load-scene';

export interface PlayerOptions {
  autoplay?: boolean;
  loop?: boolean;
  speed?: number;
  /** Start here (seconds) rather than at 0. */
  time?: number;
  background?: Background;
  /** Let visitors orbit the camera (drag) and zoom (wheel). */
  orbit?: boolean;
}

export interface ContactEventDetail {
  /** The two objects' names, and their ids. */
  a: string;
  b: string;
  aId: string;
  bId: string;
  /** Scene seconds at which the contact begins. */
  time: number;
  point: Vec3;
  normal: Vec3;
}

export interface Player extends EventTarget {
  /** Resolves when the first frame is drawn (true) or the scene failed to load (false). */
  readonly ready: Promise<boolean>;
  readonly duration: number;
  readonly time: number;
  readonly playing: boolean;
  readonly document: SceneDoc | null;
  play(): void;
  pause(): void;
  /** Draws the scene at exactly `seconds` (clamped to the scene), now. */
  seek(seconds: number): void;
  setSpeed(speed: number): void;
  setLoop(loop: boolean): void;
  /** Draws again at the canvas's current size (the element calls it when it is resized). */
  resize(): void;
  dispose(): void;
}

/** Frames longer than this (a tab that was away) advance the scene by only this much. */
const MAX_STEP = 0.1;

export function createPlayer(canvas: HTMLCanvasElement, source: SceneSource | string, options: PlayerOptions = {}): Player {
  return new ScenePlayer(canvas, typeof source === 'string' ? { url: source } : source, options);
}

class ScenePlayer extends EventTarget implements Player {
  readonly ready: Promise<boolean>;
  document: SceneDoc | null = null;
  time = 0;
  playing = false;
  private renderer: SceneRenderer | null = null;
  private markers: ContactMarker[] = [];
  private speed: number;
  private loop: boolean;
  private frame = 0;
  private last = 0;
  private disposed = false;
  private controls: VisitorOrbit | null = null;
  private readonly abort = new AbortController();

  constructor(
    private readonly canvas: HTMLCanvasElement,
    source: SceneSource,
    private readonly options: PlayerOptions,
  ) {
    super();
    this.speed = finiteOr(options.speed, 1);
    this.loop = options.loop ?? false;
    this.ready = this.start(source).catch((error) => {
      this.fail([`(player): ${error instanceof Error ? error.message : String(error)}`]);
      return false;
    });
  }

  get duration(): number {
    return this.document?.settings.duration ?? 0;
  }

  play(): void {
    if (!this.renderer || this.playing || this.disposed) return;
    if (this.time >= this.duration) this.time = 0;
    this.playing = true;
    this.last = performance.now();
    this.frame = requestAnimationFrame(this.tick);
    this.dispatchEvent(new Event('play'));
  }

  pause(): void {
    if (!this.playing) return;
    this.playing = false;
    cancelAnimationFrame(this.frame);
    this.dispatchEvent(new Event('pause'));
  }

  seek(seconds: number): void {
    if (!Number.isFinite(seconds)) return;
    this.time = Math.min(Math.max(seconds, 0), this.duration);
    this.draw();
    this.dispatchEvent(new Event('timeupdate'));
  }

  setSpeed(speed: number): void {
    if (Number.isFinite(speed) && speed > 0) this.speed = speed;
  }

  setLoop(loop: boolean): void {
    this.loop = loop;
  }

  resize(): void {
    const renderer = this.renderer;
    if (!renderer) return;
    const [width, height] = canvasSize(this.canvas);
    renderer.setSize(width, height);
    this.draw();
  }

  dispose(): void {
    this.disposed = true;
    this.pause();
    this.abort.abort();
    this.controls?.dispose();
    this.renderer?.dispose();
    this.renderer = null;
  }

  private async start(source: SceneSource): Promise<boolean> {
    const result = await loadScene(source, this.abort.signal);
    if (this.disposed) return false;
    if (!result.ok) {
      this.fail(result.errors);
      return false;
    }
    const doc = result.doc;
    const [width, height] = canvasSize(this.canvas);
    const renderer = await SceneRenderer.create(doc, { canvas: this.canvas, width, height, camera: cameraViewOf(doc.settings.camera), background: this.options.background, pixelRatio: 1 });
    if (this.disposed) {
      renderer.dispose();
      return false;
    }
    this.document = doc;
    this.renderer = renderer;
    if (this.options.orbit) this.orbit(renderer, doc);
    this.time = Math.min(Math.max(finiteOr(this.options.time, 0), 0), doc.settings.duration);
    this.draw();
    this.dispatchEvent(new Event('ready'));
    // The markers after the first frame: a sweep takes a few milliseconds for a paper-sized scene.
    this.markers = contactMarkers(doc);
    if (this.options.autoplay) this.play();
    return true;
  }

  private readonly tick = (now: number) => {
    if (!this.playing) return;
    const step = Math.min((now - this.last) / 1000, MAX_STEP) * this.speed;
    this.last = now;
    const from = this.time;
    let to = from + step;
    const end = this.duration;
    if (to >= end) {
      this.contactsBetween(from, end);
      if (this.loop) {
        to = (to - end) % end;
        this.contactsBetween(-1, to);
        this.time = to;
        this.dispatchEvent(new Event('loop'));
      } else {
        this.time = end;
        this.draw();
        this.playing = false;
        this.dispatchEvent(new Event('end'));
        return;
      }
    } else {
      this.contactsBetween(from, to);
      this.time = to;
    }
    this.draw();
    this.frame = requestAnimationFrame(this.tick);
  };

  /** Fires `contact` for each marker that begins in (from, to]. */
  private contactsBetween(from: number, to: number): void {
    const doc = this.document;
    if (!doc) return;
    for (const marker of this.markers) {
      if (marker.start <= from || marker.start > to) continue;
      const name = (id: string) => doc.objects.find((o) => o.id === id)?.name ?? id;
      const detail: ContactEventDetail = { a: name(marker.a), b: name(marker.b), aId: marker.a, bId: marker.b, time: marker.start, point: marker.point, normal: marker.normal };
      this.dispatchEvent(new CustomEvent('contact', { detail }));
    }
  }

  private draw(): void {
    try {
      this.renderer?.renderAt(this.time);
    } catch (error) {
      this.pause();
      this.fail([`(player): the scene could not be drawn (${error instanceof Error ? error.message : String(error)})`]);
    }
  }

  private orbit(renderer: SceneRenderer, doc: SceneDoc): void {
    this.controls = new VisitorOrbit(renderer.activeCamera, cameraViewOf(doc.settings.camera).target, this.canvas, () => !this.playing && this.draw());
  }

  private fail(errors: string[]): void {
    this.dispatchEvent(new CustomEvent('error', { detail: { message: errors[0] ?? 'the scene could not be played', errors } }));
  }
}

function finiteOr(value: number | undefined, fallback: number): number {
  return value !== undefined && Number.isFinite(value) ? value : fallback;
}

/** The canvas's drawn size in device pixels (at least 1 × 1, for a canvas not yet laid out). */
function canvasSize(canvas: HTMLCanvasElement): [number, number] {
  const ratio = Math.min(globalThis.devicePixelRatio || 1, 2);
  const width = Math.max(1, Math.round((canvas.clientWidth || canvas.width || 300) * ratio));
  const height = Math.max(1, Math.round((canvas.clientHeight || canvas.height || 150) * ratio));
  return [width, height];
}
