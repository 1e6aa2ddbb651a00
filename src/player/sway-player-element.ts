// <sway-player>: the player as an element anyone can put in a page. Sized by CSS (300 × 150 by
// default, like a canvas); attributes: src or scene, autoplay, loop, speed, time, controls,
// background, camera="orbit". It pauses off-screen and in a hidden tab, and honours
// prefers-reduced-motion by starting paused on its first frame. Its events are the player's.
import { createPlayer, type Player } from './player';
import type { Background } from '../render/scene-renderer';

const STYLE = `
:host { display: inline-block; position: relative; width: 300px; height: 150px; contain: content; }
canvas { display: block; width: 100%; height: 100%; }
canvas:focus-visible { outline: 2px solid #4d7cff; outline-offset: -2px; }
.controls { position: absolute; left: 0; right: 0; bottom: 0; display: flex; gap: 8px; align-items: center; padding: 6px 8px; background: linear-gradient(transparent, rgba(0,0,0,0.45)); }
button { font: 13px system-ui, sans-serif; border: 0; border-radius: 4px; padding: 3px 10px; background: rgba(255,255,255,0.92); color: #1c2230; cursor: pointer; }
input[type=range] { flex: 1; }
.error { position: absolute; inset: 0; margin: 0; padding: 12px; font: 13px/1.4 system-ui, sans-serif; color: #7a1417; background: #fff4f4; overflow: auto; }
`;

export class SwayPlayerElement extends HTMLElement {
  static observedAttributes = ['src', 'scene', 'speed', 'loop', 'time', 'background', 'controls'];
  /** The running player (null before connection or after the element leaves the page). */
  player: Player | null = null;
  /** What went wrong with the last scene given, if it could not be played. */
  lastError: { message: string; errors: string[] } | null = null;
  private readonly canvas = document.createElement('canvas');
  private readonly root: ShadowRoot;
  private controlsBar: HTMLDivElement | null = null;
  private scrubberFrame = 0;
  private observers: { disconnect(): void }[] = [];
  private onScreen = true;
  /** Whether playback is wanted (autoplay or play()); visibility may still hold it paused. */
  private wanted = false;

  constructor() {
    super();
    this.root = this.attachShadow({ mode: 'open' });
    const style = document.createElement('style');
    style.textContent = STYLE;
    this.canvas.setAttribute('part', 'canvas');
    this.root.append(style, this.canvas);
  }

  connectedCallback(): void {
    this.load();
    const resize = new ResizeObserver(() => this.player?.resize());
    resize.observe(this);
    const visible = new IntersectionObserver((entries) => {
      this.onScreen = entries[entries.length - 1]!.isIntersecting;
      this.follow();
    });
    visible.observe(this);
    document.addEventListener('visibilitychange', this.follow);
    this.observers = [resize, visible, { disconnect: () => document.removeEventListener('visibilitychange', this.follow) }];
  }

  disconnectedCallback(): void {
    for (const observer of this.observers) observer.disconnect();
    this.observers = [];
    this.player?.dispose();
    this.player = null;
  }

  attributeChangedCallback(name: string, before: string | null, after: string | null): void {
    if (before === after || !this.isConnected || !this.player) return;
    if (name === 'src' || name === 'scene' || name === 'background') this.load();
    else if (name === 'speed') this.player.setSpeed(Number(after ?? 1));
    else if (name === 'loop') this.player.setLoop(after !== null);
    else if (name === 'time') this.player.seek(Number(after));
    else if (name === 'controls') this.showControls();
  }

  play(): void {
    this.wanted = true;
    this.follow();
  }

  pause(): void {
    this.wanted = false;
    this.player?.pause();
  }

  seek(seconds: number): void {
    this.player?.seek(seconds);
  }

  /** Resolves when the scene's first frame is drawn (true) or it could not be played (false). */
  get ready(): Promise<boolean> {
    return this.player?.ready ?? Promise.resolve(false);
  }

  get duration(): number {
    return this.player?.duration ?? 0;
  }

  get currentTime(): number {
    return this.player?.time ?? 0;
  }

  private load(): void {
    this.player?.dispose();
    this.root.querySelector('.error')?.remove();
    this.lastError = null;
    const scene = this.getAttribute('scene');
    const src = this.getAttribute('src');
    if (!scene && !src) return;
    const reduced = matchMedia('(prefers-reduced-motion: reduce)').matches;
    this.wanted = this.hasAttribute('autoplay') && !reduced;
    const player = createPlayer(this.canvas, scene ? { scene } : { url: new URL(src!, document.baseURI).href }, {
      loop: this.hasAttribute('loop'),
      speed: Number(this.getAttribute('speed') ?? 1),
      time: Number(this.getAttribute('time') ?? 0),
      background: backgroundOf(this.getAttribute('background')),
      orbit: this.getAttribute('camera') === 'orbit',
    });
    this.player = player;
    for (const type of ['ready', 'play', 'pause', 'end', 'loop', 'contact', 'timeupdate']) {
      player.addEventListener(type, (event) => {
        if (type === 'end') this.wanted = false;
        this.updateControls();
        this.dispatchEvent(event instanceof CustomEvent ? new CustomEvent(type, { detail: event.detail }) : new Event(type));
      });
    }
    player.addEventListener('error', (event) => {
      const detail = (event as CustomEvent<{ message: string; errors: string[] }>).detail;
      this.lastError = detail;
      const box = document.createElement('pre');
      box.className = 'error';
      box.setAttribute('role', 'alert');
      box.textContent = `This Sway scene could not be played.\n${detail.errors.slice(0, 5).join('\n')}`;
      this.root.append(box);
      this.dispatchEvent(new CustomEvent('error', { detail }));
    });
    void player.ready.then((ok) => {
      if (!ok || player !== this.player) return;
      this.showControls();
      this.follow();
    });
  }

  /** Plays when playback is wanted and the element can be seen; pauses otherwise. */
  private readonly follow = () => {
    const player = this.player;
    if (!player) return;
    if (this.wanted && this.onScreen && !document.hidden) player.play();
    else player.pause();
  };

  private showControls(): void {
    this.controlsBar?.remove();
    this.controlsBar = null;
    if (!this.hasAttribute('controls') || !this.player?.document) return;
    const bar = document.createElement('div');
    bar.className = 'controls';
    bar.setAttribute('part', 'controls');
    const button = document.createElement('button');
    button.type = 'button';
    button.addEventListener('click', () => (this.player?.playing ? this.pause() : this.play()));
    const scrubber = document.createElement('input');
    scrubber.type = 'range';
    scrubber.min = '0';
    scrubber.max = String(this.player.duration);
    scrubber.step = String(1 / this.player.document.settings.fps);
    scrubber.setAttribute('aria-label', 'Time');
    scrubber.addEventListener('input', () => {
      this.pause();
      this.player?.seek(Number(scrubber.value));
    });
    bar.append(button, scrubber);
    this.root.append(bar);
    this.controlsBar = bar;
    this.updateControls();
  }

  private updateControls(): void {
    const bar = this.controlsBar;
    const player = this.player;
    if (!bar || !player) return;
    const [button, scrubber] = bar.children as unknown as [HTMLButtonElement, HTMLInputElement];
    const label = player.playing ? 'Pause' : 'Play';
    if (button.textContent !== label) button.textContent = label;
    scrubber.value = String(player.time);
    // While it plays, the scrubber follows the time once a frame (the player sends no event per frame).
    if (player.playing && !this.scrubberFrame) {
      this.scrubberFrame = requestAnimationFrame(() => {
        this.scrubberFrame = 0;
        this.updateControls();
      });
    }
  }
}

function backgroundOf(value: string | null): Background | undefined {
  if (!value) return undefined;
  if (value === 'transparent') return { kind: 'transparent' };
  return { kind: 'color', color: value };
}

/** Defines <sway-player> once (a page that loads the script twice keeps the first). */
export function defineSwayPlayer(): void {
  if (!customElements.get('sway-player')) customElements.define('sway-player', SwayPlayerElement);
}
