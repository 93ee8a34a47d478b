// Owns the server's image on the page: decodes Watch frames (PNG/JPEG) onto the image canvas
// in arrival order, drops frames rendered before the page's latest camera or edit, keeps the
// false-colour legend of the frame shown, and reads the pixel under the cursor. The canvas's
// data-shown-version, data-expected-version and data-first-frame-ms say what it shows, and
// data-shown-received-ms and data-shown-decoded-ms when the frame shown arrived and was
// decoded (performance.now(); it was drawn when data-shown-version changed).
import { FrameEncoding, FrameKind, type Frame } from '../gen/lightscope/v1/events_pb';
import type { Legend } from '../falseColourValue';

export class ImageLayer {
  private context: CanvasRenderingContext2D;
  private decoding = false;
  private next: { frame: Frame; receivedMs: number } | null = null;
  private minVersion = 0n;
  legend: Legend | null = null;
  logScale = false;  // as subscribed: frames do not say whether their legend is logarithmic
  ticks: number[] = [];
  shownVersion = -1n;  // scene version of the frame on screen
  onShown: (frame: Frame) => void = () => {};

  constructor(private canvas: HTMLCanvasElement) {
    this.context = canvas.getContext('2d', { willReadFrequently: true })!;
  }

  // Frames of an older scene version than this are skipped (they show the previous camera).
  expectVersion(version: bigint): void {
    if (version > this.minVersion) this.minVersion = version;
    this.canvas.dataset.expectedVersion = String(this.minVersion);
  }

  show(frame: Frame): void {
    if (frame.sceneVersion < this.minVersion) return;
    this.next = { frame, receivedMs: performance.now() };
    if (!this.decoding) void this.drain();
  }

  // The sRGB colour of the image at (u, v) in [0, 1]^2 from the top left.
  pixel(u: number, v: number): [number, number, number] | null {
    const { width, height } = this.canvas;
    if (!width || !height || u < 0 || v < 0 || u >= 1 || v >= 1) return null;
    const d = this.context.getImageData(Math.floor(u * width), Math.floor(v * height), 1, 1).data;
    return [d[0], d[1], d[2]];
  }

  private async drain(): Promise<void> {
    this.decoding = true;
    while (this.next) {
      const { frame, receivedMs } = this.next;
      this.next = null;
      try {
        const type = frame.encoding === FrameEncoding.JPEG ? 'image/jpeg' : 'image/png';
        const bitmap = await createImageBitmap(new Blob([frame.data as Uint8Array<ArrayBuffer>], { type }));
        const decodedMs = performance.now();
        if (frame.sceneVersion < this.minVersion) { bitmap.close(); continue; }
        if (this.canvas.width !== bitmap.width || this.canvas.height !== bitmap.height) {
          this.canvas.width = bitmap.width;
          this.canvas.height = bitmap.height;
        }
        this.context.drawImage(bitmap, 0, 0);
        bitmap.close();
        this.legend = frame.kind === FrameKind.FALSE_COLOUR && frame.legendRgb.length === 768
          ? { rgb: frame.legendRgb, min: frame.rangeMin, max: frame.rangeMax, log: this.logScale,
              unit: frame.unit }
          : null;
        this.ticks = frame.ticks;
        this.shownVersion = frame.sceneVersion;
        // For the page benchmark (bench/page-speed.mjs): what is on screen, and since when.
        this.canvas.dataset.shownReceivedMs = receivedMs.toFixed(1);
        this.canvas.dataset.shownDecodedMs = decodedMs.toFixed(1);
        this.canvas.dataset.shownVersion = String(frame.sceneVersion);
        this.canvas.dataset.firstFrameMs ??= performance.now().toFixed(1);
        this.onShown(frame);
      } catch (e) {
        console.warn('frame decode failed', e);
      }
    }
    this.decoding = false;
  }
}
