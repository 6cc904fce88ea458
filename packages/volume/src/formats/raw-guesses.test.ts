// Raw layout guesses: from the name where it says something, from the byte count where it does not, ranked.
import { describe, expect, it } from "vitest";
import { guessRawLayouts, rawNameHints } from "./raw-guesses.ts";

const brief = (g: ReturnType<typeof guessRawLayouts>) =>
  g.map((x) => `${x.dims.join("x")} ${x.type} ${x.endian} +${x.headerBytes}`);

describe("rawNameHints", () => {
  it("reads size, type, byte order and spacing from a name", () => {
    expect(rawNameHints("data/head_256x256x178_u16_be_0.5x0.5x1.2.raw")).toEqual({
      dims: [256, 256, 178],
      type: "uint16",
      endian: "big",
      spacing: [0.5, 0.5, 1.2],
    });
    expect(rawNameHints("foot_256x256x256_uint8.raw")).toEqual({ dims: [256, 256, 256], type: "uint8" });
    expect(rawNameHints("big.raw")).toEqual({});
  });
});

describe("guessRawLayouts", () => {
  it("puts the name's layout first when it fits the size, and finds a header after it", () => {
    const g = guessRawLayouts(256 * 256 * 178, "foot_256x256x178_uint8.raw");
    expect(g[0]).toEqual({
      dims: [256, 256, 178],
      type: "uint8",
      endian: "little",
      spacing: [1, 1, 1],
      headerBytes: 0,
      reason: "the file name says 256x256x178, uint8",
    });
    expect(brief(guessRawLayouts(256 * 256 * 178 + 512, "foot_256x256x178_uint8.raw"))[0]).toBe(
      "256x256x178 uint8 little +512",
    );
  });

  it("proposes cubes and square slices of the byte count", () => {
    expect(brief(guessRawLayouts(256 ** 3, "x.raw")).slice(0, 3)).toEqual([
      "256x256x256 uint8 little +0",
      "128x128x128 float64 little +0",
      "256x256x128 uint16 little +0",
    ]);
    const ct = brief(guessRawLayouts(512 * 512 * 300 * 2, "scan.raw"));
    expect(ct.slice(0, 3)).toEqual([
      "512x512x600 uint8 little +0",
      "512x512x300 uint16 little +0",
      "512x512x300 uint16 big +0",
    ]);
    expect(guessRawLayouts(7, "tiny.raw")).toEqual([]);
  });

  it("judges the byte order of 16-bit data and floats from the bytes", () => {
    // A smooth big-endian ramp: read little-endian, neighbours jump by about 256.
    const be = new Uint8Array(2 * 16 ** 3);
    const view = new DataView(be.buffer);
    for (let i = 0; i < 16 ** 3; i++) view.setUint16(2 * i, 1000 + (i % 300), false);
    const g16 = guessRawLayouts(be.length, "u16.raw", be).filter((x) => x.type === "uint16");
    expect(brief(g16).slice(0, 2)).toEqual(["16x16x16 uint16 big +0", "16x16x16 uint16 little +0"]);
    const f = new Float32Array(16 ** 3).map((_, i) => Math.sin(i / 10) * 3.5);
    const g32 = guessRawLayouts(f.byteLength, "f.raw", new Uint8Array(f.buffer));
    expect(brief(g32)[0]).toBe("16x16x16 float32 little +0");
  });
});
