// Reads a rendered frame back as RGBA bytes, top row first (through a 2D canvas, which also
// un-premultiplies a transparent frame's colours).
export class CanvasPixels {
  private readonly canvas = document.createElement('canvas');
  private readonly context: CanvasRenderingContext2D;

  constructor(width: number, height: number) {
    this.canvas.width = width;
    this.canvas.height = height;
    this.context = this.canvas.getContext('2d', { willReadFrequently: true })!;
  }

  read(source: HTMLCanvasElement): Uint8ClampedArray {
    const { width, height } = this.canvas;
    this.context.clearRect(0, 0, width, height);
    this.context.drawImage(source, 0, 0, width, height);
    return this.context.getImageData(0, 0, width, height).data;
  }
}
