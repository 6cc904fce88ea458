import { readFileSync } from "node:fs";
import type { RgbaImage } from "@volumevisual/renderer/core";
import { describe, expect, it } from "vitest";
import { decodePng } from "../testing/png.ts";
import { differenceImage } from "./difference-image.ts";

const WHITE = [255, 255, 255] as const;
function fixture(name: string): RgbaImage {
  const png = decodePng(readFileSync(new URL(`./fixtures/ssim/${name}`, import.meta.url)));
  return { width: png.width, height: png.height, pixels: png.data };
}
const reference = fixture("blob-white.png");

function withSquare(image: RgbaImage, x0: number, y0: number, side: number, rgb: [number, number, number]): RgbaImage {
  const pixels = Uint8Array.from(image.pixels);
  for (let y = y0; y < y0 + side; y++)
    for (let x = x0; x < x0 + side; x++) pixels.set([...rgb, 255], (y * image.width + x) * 4);
  return { ...image, pixels };
}

/** Context pixels are gray; the ramp (yellow to red) always pulls red above blue. */
function highlighted(image: RgbaImage): number[] {
  const at: number[] = [];
  for (let i = 0; i < image.width * image.height; i++) if (image.pixels[i * 4] !== image.pixels[i * 4 + 2]) at.push(i);
  return at;
}

describe("differenceImage", () => {
  it("marks nothing for identical images and keeps their size", () => {
    const out = differenceImage(reference, reference, { background: WHITE });
    expect([out.width, out.height, out.pixels.length]).toEqual([128, 128, 128 * 128 * 4]);
    expect(highlighted(out)).toEqual([]);
  });

  it("marks exactly the square where the images differ", () => {
    const student = withSquare(reference, 50, 40, 10, [40, 60, 200]);
    const out = differenceImage(student, reference, { background: WHITE });
    const marked = highlighted(out);
    expect(marked.length).toBe(100);
    for (const i of marked) {
      expect(i % 128).toBeGreaterThanOrEqual(50);
      expect(i % 128).toBeLessThan(60);
      expect(Math.floor(i / 128)).toBeGreaterThanOrEqual(40);
      expect(Math.floor(i / 128)).toBeLessThan(50);
    }
  });

  it("shows an object the student left out", () => {
    const out = differenceImage(fixture("empty-white.png"), reference, { background: WHITE });
    const objectPixels = highlighted(differenceImage(reference, fixture("empty-white.png"), { background: WHITE }));
    expect(highlighted(out)).toEqual(objectPixels);
    expect(objectPixels.length).toBeGreaterThan(0.2 * 128 * 128);
  });

  it("leaves an imperceptible difference unmarked and grows redder with the difference", () => {
    const faint = withSquare(reference, 0, 0, 4, [254, 255, 255]);
    expect(highlighted(differenceImage(faint, reference, { background: WHITE }))).toEqual([]);
    const empty = fixture("empty-white.png");
    const out = differenceImage(withSquare(withSquare(empty, 0, 0, 4, [245, 245, 245]), 10, 0, 4, [0, 0, 0]), empty, {
      background: WHITE,
    });
    const green = (x: number) => out.pixels[x * 4 + 1]!;
    expect(highlighted(out).length).toBe(32);
    expect(green(10)).toBeLessThan(green(0));
    expect(out.pixels[10 * 4]).toBeGreaterThan(200);
  });

  it("draws the reference's object lighter than its background, on white and on black questions", () => {
    for (const [name, background] of [
      ["blob-white.png", WHITE],
      ["blob-black.png", [0, 0, 0]],
    ] as const) {
      const image = fixture(name);
      const out = differenceImage(image, image, { background });
      const center = (64 * 128 + 64) * 4;
      expect(out.pixels[center]).toBeGreaterThan(out.pixels[0]! + 40);
    }
  });

  it("refuses images of different sizes", () => {
    const small: RgbaImage = { width: 2, height: 2, pixels: new Uint8Array(16) };
    expect(() => differenceImage(small, reference, { background: WHITE })).toThrow(/differ in size/);
  });
});
