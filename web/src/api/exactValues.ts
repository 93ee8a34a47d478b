// Owns the float image behind the hover readout: while the pointer is over a false-colour image
// of luminance or RGB mean, a second Watch of HALF beauty frames (the radiance the server maps,
// at the same size, 2 per second) so the value under the cursor is the server's number rather
// than one read back from the colour map. Closed as soon as it is not needed (a 512² HALF
// frame is 1.5 MB).
import { FrameEncoding, FrameKind, type Frame } from '../gen/lightscope/v1/events_pb';
import { decodeHalf, photometricValue, type HalfImage } from '../halfFloat';
import type { QuantityName } from '../state/uiState';
import type { Api } from './client';
import { SessionStream } from './sessionStream';

export class ExactValues {
  private stream: SessionStream;
  private image: (HalfImage & { version: bigint }) | null = null;
  private wanted = '';

  constructor(api: Api, private sessionId: string) {
    this.stream = new SessionStream(api, (e) => {
      if (e.event.case === 'frame') this.keep(e.event.value);
    }, () => {});
  }

  // Opens (size: the displayed frame's longer side) or closes the stream.
  want(on: boolean, size: number): void {
    const key = on ? String(size) : '';
    if (key === this.wanted) return;
    this.wanted = key;
    if (!on) { this.stream.close(); this.image = null; return; }
    this.stream.watch({ sessionId: this.sessionId, frames: {
      kind: FrameKind.BEAUTY, encoding: FrameEncoding.HALF, maxWidth: size, maxHeight: size, maxRateHz: 2 } });
  }

  // The value at (u, v), from a frame of the same scene version as the one shown; else null.
  value(u: number, v: number, quantity: QuantityName, shownVersion: bigint): number | null {
    const image = this.image;
    return image && image.version === shownVersion ? photometricValue(image, u, v, quantity) : null;
  }

  private keep(frame: Frame): void {
    if (frame.encoding !== FrameEncoding.HALF || frame.data.length !== frame.width * frame.height * 6) return;
    this.image = { width: frame.width, height: frame.height, rgb: decodeHalf(frame.data),
                   version: frame.sceneVersion };
  }
}
