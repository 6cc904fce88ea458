import { defaultRenderParams, type RenderParams } from "@volumevisual/quiz-schema";
import { describe, expect, it } from "vitest";
import { decodeViewState, encodeViewState, linkVariable } from "./url-state.ts";

const defaults: RenderParams = defaultRenderParams({
  dataset: { id: "climate", variable: "salt" },
  valueRange: [0, 255],
});

function unitQuat(seed: number): [number, number, number, number] {
  const q = [Math.sin(seed), Math.cos(seed * 1.7), Math.sin(seed * 0.3 + 1), Math.cos(seed * 2.9)];
  const n = Math.hypot(...q);
  return q.map((x) => x / n) as [number, number, number, number];
}

const changed: RenderParams = {
  ...defaults,
  transferFunction: {
    colorNodes: [
      { value: 0, color: "#102030" },
      { value: 0.333333333333, color: "#abcdef" },
      { value: 1, color: "#ff0000" },
    ],
    opacityNodes: [
      { value: 0, opacity: 0 },
      { value: 0.1234567891234, opacity: 0.0153 },
      { value: 1, opacity: 0.9 },
    ],
  },
  samplingRate: 2.5,
  lighting: { enabled: false, ambient: 0.21, diffuse: 0.64, specular: 0.05, shininess: 77, contrast: 0.9 },
  cutting: { x: [0.1, 0.9], y: [0, 0.5], z: [0.25, 1] },
  view: {
    rotation: unitQuat(0.7),
    translateX: -0.123456789,
    translateY: 1e-7,
    scale: 1.4142135623730951,
    projection: "orthographic",
  },
  isovalue: 206.19140625,
  axes: true,
  background: "#000000",
};

describe("view state in the URL", () => {
  it("round-trips every field exactly, including full-precision doubles", () => {
    for (const seed of [0.1, 0.7, 2.3, 5.9]) {
      const params = { ...changed, view: { ...changed.view, rotation: unitQuat(seed) } };
      const query = encodeViewState({ params, viewMode: "superimposed" });
      const back = decodeViewState(query, defaults);
      expect(back.problems).toEqual([]);
      expect(back.viewMode).toBe("superimposed");
      expect(back.params).toEqual(params);
    }
  });

  it("writes a readable query with no characters that need escaping", () => {
    const query = encodeViewState({ params: defaults, viewMode: "side-by-side" });
    expect(query).toMatch(/^v=1&var=salt&mode=side&tfc=/);
    expect(query).toMatch(/^[A-Za-z0-9=&.,_-]+$/);
    expect(query).toContain(
      "&light=1,0.3,0.7,0.4,32,0.2&cut=0,1,0,1,0,1&view=0,0,0,1,0,0,1,p&iso=127.5&axes=0&bg=ffffff",
    );
    expect(encodeURI(query)).toBe(query);
  });

  it("opens the defaults when the link has no view state", () => {
    expect(decodeViewState("?var=salt", defaults)).toEqual({
      params: defaults,
      viewMode: "side-by-side",
      problems: [],
    });
    expect(linkVariable("?var=temp")).toBe("temp");
    expect(linkVariable("?var=..%2F")).toBeNull();
  });

  it("keeps the defaults for parts that do not parse, and names them", () => {
    const good = encodeViewState({ params: changed, viewMode: "side-by-side" });
    const broken = good
      .replace(/cut=[^&]*/, "cut=0.9,0.1,0,1,0,1") // min above max
      .replace(/rate=[^&]*/, "rate=99") // out of range
      .replace(/tfc=[^&]*/, "tfc=0_zzzzzz")
      .replace(/view=[^&]*/, "view=1,2,3")
      .replace(/iso=[^&]*/, "iso=12abc");
    const back = decodeViewState(broken, defaults);
    expect(back.problems.sort()).toEqual(
      ["cutting planes", "isovalue", "sampling rate", "transfer function colors", "view"].sort(),
    );
    expect(back.params.cutting).toEqual(defaults.cutting);
    expect(back.params.samplingRate).toBe(defaults.samplingRate);
    expect(back.params.transferFunction.colorNodes).toEqual(defaults.transferFunction.colorNodes);
    expect(back.params.transferFunction.opacityNodes).toEqual(changed.transferFunction.opacityNodes);
    expect(back.params.view).toEqual(defaults.view);
    expect(back.params.isovalue).toBe(defaults.isovalue);
    expect(back.params.lighting).toEqual(changed.lighting);
  });

  it("sorts nodes and lower-cases colors as the schema does", () => {
    const back = decodeViewState("v=1&tfc=1_FF0000,0_00ff00", defaults);
    expect(back.params.transferFunction.colorNodes).toEqual([
      { value: 0, color: "#00ff00" },
      { value: 1, color: "#ff0000" },
    ]);
  });

  it("flags a link from a newer format but still reads what it can", () => {
    const query = encodeViewState({ params: changed, viewMode: "side-by-side" }).replace("v=1", "v=2");
    const back = decodeViewState(query, defaults);
    expect(back.problems).toEqual(["link version"]);
    expect(back.params.samplingRate).toBe(2.5);
  });
});
