// camera="orbit" (issue 23): a visitor turns the camera about the scene's target by dragging, and
// zooms with the wheel, a pinch, or the keyboard (arrows turn, + and − zoom) once the canvas has
// focus. three's OrbitControls does this and more (pan, damping, touch gestures by mode) for about
// 5 KB gzip of the player's 200 KB budget; this is the part a viewer needs, with OrbitControls'
// feel: a drag across the canvas's height turns the camera a full circle.
import { Spherical, Vector3, type PerspectiveCamera } from 'three';

/** The camera stays above the ground plane, as the editor's orbit keeps it (OrbitControls' maxPolarAngle there). */
const MAX_POLAR = Math.PI * 0.495;
const MIN_POLAR = 0.01;
/** How far a zoom may go from where the scene's camera stands, as a factor of its distance. */
const ZOOM_RANGE = 8;
const KEY_TURN = Math.PI / 24;
const KEY_ZOOM = 1.15;

export class VisitorOrbit {
  private readonly spherical = new Spherical();
  private readonly offset = new Vector3();
  private readonly abort = new AbortController();
  private readonly pointers = new Map<number, { x: number; y: number }>();
  private readonly minRadius: number;
  private readonly maxRadius: number;

  constructor(
    private readonly camera: PerspectiveCamera,
    private readonly target: Vector3,
    private readonly element: HTMLElement,
    private readonly changed: () => void,
  ) {
    this.spherical.setFromVector3(this.offset.copy(camera.position).sub(target));
    this.minRadius = this.spherical.radius / ZOOM_RANGE;
    this.maxRadius = this.spherical.radius * ZOOM_RANGE;
    this.apply();
    const signal = this.abort.signal;
    element.style.touchAction = 'none';
    // Reachable and named for keyboard and screen-reader users, unless the page has done so.
    if (!element.hasAttribute('tabindex')) element.tabIndex = 0;
    if (!element.hasAttribute('aria-label')) element.setAttribute('aria-label', 'Animated 3D scene: drag or use the arrow keys to turn it, + and − to zoom');
    element.addEventListener('pointerdown', this.down, { signal });
    element.addEventListener('pointermove', this.move, { signal });
    element.addEventListener('pointerup', this.up, { signal });
    element.addEventListener('pointercancel', this.up, { signal });
    element.addEventListener('wheel', this.wheel, { signal, passive: false });
    element.addEventListener('keydown', this.key, { signal });
  }

  /** Turns by (azimuth, polar) radians and scales the distance, then redraws. */
  turn(azimuth: number, polar: number, zoom = 1): void {
    this.spherical.theta += azimuth;
    this.spherical.phi = Math.min(Math.max(this.spherical.phi + polar, MIN_POLAR), MAX_POLAR);
    this.spherical.radius = Math.min(Math.max(this.spherical.radius * zoom, this.minRadius), this.maxRadius);
    this.apply();
    this.changed();
  }

  dispose(): void {
    this.abort.abort();
  }

  private apply(): void {
    this.camera.position.copy(this.target).add(this.offset.setFromSpherical(this.spherical));
    this.camera.lookAt(this.target);
  }

  private readonly down = (event: PointerEvent) => {
    if (event.pointerType === 'mouse' && event.button !== 0) return;
    this.element.setPointerCapture?.(event.pointerId);
    this.pointers.set(event.pointerId, { x: event.clientX, y: event.clientY });
  };

  private readonly move = (event: PointerEvent) => {
    const last = this.pointers.get(event.pointerId);
    if (!last) return;
    const height = this.element.clientHeight || 1;
    if (this.pointers.size === 1) {
      this.turn((-2 * Math.PI * (event.clientX - last.x)) / height, (-2 * Math.PI * (event.clientY - last.y)) / height);
    } else {
      // A pinch: the distance between two fingers before and after this one moved.
      const other = [...this.pointers].find(([id]) => id !== event.pointerId)![1];
      const before = Math.hypot(last.x - other.x, last.y - other.y);
      const after = Math.hypot(event.clientX - other.x, event.clientY - other.y);
      if (before > 0 && after > 0) this.turn(0, 0, before / after);
    }
    last.x = event.clientX;
    last.y = event.clientY;
  };

  private readonly up = (event: PointerEvent) => {
    this.pointers.delete(event.pointerId);
  };

  private readonly wheel = (event: WheelEvent) => {
    event.preventDefault();
    this.turn(0, 0, Math.exp(Math.max(-1, Math.min(1, event.deltaY / 500))));
  };

  private readonly key = (event: KeyboardEvent) => {
    const step = { ArrowLeft: [KEY_TURN, 0, 1], ArrowRight: [-KEY_TURN, 0, 1], ArrowUp: [0, -KEY_TURN, 1], ArrowDown: [0, KEY_TURN, 1], '+': [0, 0, 1 / KEY_ZOOM], '=': [0, 0, 1 / KEY_ZOOM], '-': [0, 0, KEY_ZOOM] }[event.key];
    if (!step) return;
    event.preventDefault();
    this.turn(step[0]!, step[1]!, step[2]!);
  };
}
