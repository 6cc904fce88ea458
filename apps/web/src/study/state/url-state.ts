// The whole view state in the address: a shared link restores exactly the same view. The query
// is readable and every number is written in its shortest exact form (String(x) round-trips a double), so the
// decoded state equals the encoded one and the panels draw the same pixels. Each part is validated with the
// RenderParams schemas; a part that does not parse keeps the data set's default and is reported, never fatal.
//   /study/climate?v=1&var=salt&mode=super&tfc=0_3b4cc0,1_b40426&tfo=0_0,1_0.3&rate=1
//     &light=1,0.3,0.7,0.4,32,0.2&cut=0,1,0,1,0,1&view=0,0,0,1,0,0,1,p&iso=120&axes=0&bg=ffffff
import {
  CuttingSchema,
  HexColorSchema,
  LightingSchema,
  RenderParamsSchema,
  TransferFunctionSchema,
  ViewSchema,
  type RenderParams,
} from "@volumevisual/quiz-schema";
import { z } from "zod";

export const URL_STATE_VERSION = 1;

/** How the two panels are used: DVR beside IR, or DVR with the isosurface inside it (beside IR). */
export const ViewModeSchema = z.enum(["side-by-side", "superimposed"]);
export type ViewMode = z.infer<typeof ViewModeSchema>;

export interface ViewState {
  params: RenderParams;
  viewMode: ViewMode;
}

/** The variable a link names, if any (read before the data set's defaults are known). */
export function linkVariable(search: string): string | null {
  const v = new URLSearchParams(search).get("var");
  return v && /^[a-z0-9]+(-[a-z0-9]+)*$/.test(v) ? v : null;
}

const num = (x: number) => String(x);
const joinNums = (xs: readonly number[]) => xs.map(num).join(",");

export function encodeViewState(state: ViewState): string {
  const p = state.params;
  const l = p.lighting;
  const v = p.view;
  const parts: [string, string][] = [["v", String(URL_STATE_VERSION)]];
  if (p.dataset.variable) parts.push(["var", p.dataset.variable]);
  parts.push(
    ["mode", state.viewMode === "superimposed" ? "super" : "side"],
    ["tfc", p.transferFunction.colorNodes.map((n) => `${num(n.value)}_${n.color.slice(1)}`).join(",")],
    ["tfo", p.transferFunction.opacityNodes.map((n) => `${num(n.value)}_${num(n.opacity)}`).join(",")],
    ["rate", num(p.samplingRate)],
    ["light", [l.enabled ? "1" : "0", joinNums([l.ambient, l.diffuse, l.specular, l.shininess, l.contrast])].join(",")],
    ["cut", joinNums([...p.cutting.x, ...p.cutting.y, ...p.cutting.z])],
    [
      "view",
      [
        joinNums([...v.rotation, v.translateX, v.translateY, v.scale]),
        v.projection === "orthographic" ? "o" : "p",
      ].join(","),
    ],
    ["iso", num(p.isovalue)],
    ["axes", p.axes ? "1" : "0"],
    ["bg", p.background.slice(1)],
  );
  // Only characters that need no escaping in a query are ever written (digits, letters, . - _ ,).
  return parts.map(([k, value]) => `${k}=${value}`).join("&");
}

/** Strict number: the whole text, finite. */
function toNumber(text: string): number {
  if (!/^-?(\d+\.?\d*|\.\d+)(e[-+]?\d+)?$/i.test(text)) return Number.NaN;
  return Number(text);
}
const numbers = (text: string) => text.split(",").map(toNumber);

type Decoder<T> = (text: string) => T | undefined;

const decoders = {
  tfc: ((text) =>
    text.split(",").map((pair) => {
      const [value = "", color = ""] = pair.split("_");
      return { value: toNumber(value), color: `#${color}` };
    })) satisfies Decoder<unknown>,
  tfo: ((text) =>
    text.split(",").map((pair) => {
      const [value = "", opacity = ""] = pair.split("_");
      return { value: toNumber(value), opacity: toNumber(opacity) };
    })) satisfies Decoder<unknown>,
  light: ((text) => {
    const [on, ...rest] = text.split(",");
    const [ambient, diffuse, specular, shininess, contrast] = rest.map(toNumber);
    if (rest.length !== 5 || (on !== "0" && on !== "1")) return undefined;
    return { enabled: on === "1", ambient, diffuse, specular, shininess, contrast };
  }) satisfies Decoder<unknown>,
  cut: ((text) => {
    const n = numbers(text);
    return n.length === 6 ? { x: [n[0], n[1]], y: [n[2], n[3]], z: [n[4], n[5]] } : undefined;
  }) satisfies Decoder<unknown>,
  view: ((text) => {
    const items = text.split(",");
    const projection = items.pop();
    const n = items.map(toNumber);
    if (n.length !== 7 || (projection !== "p" && projection !== "o")) return undefined;
    return {
      rotation: [n[0], n[1], n[2], n[3]],
      translateX: n[4],
      translateY: n[5],
      scale: n[6],
      projection: projection === "o" ? "orthographic" : "perspective",
    };
  }) satisfies Decoder<unknown>,
};

/** The labels the notice uses for a part that did not parse. */
const PART_NAMES: Record<string, string> = {
  mode: "view mode",
  tfc: "transfer function colors",
  tfo: "transfer function opacities",
  rate: "sampling rate",
  light: "lighting",
  cut: "cutting planes",
  view: "view",
  iso: "isovalue",
  axes: "axes",
  bg: "background",
  v: "link version",
};

export interface DecodedViewState extends ViewState {
  /** Names of the parts that were present but not understood (they keep the defaults). */
  problems: string[];
}

/**
 * The view state of `search` over `defaults` (the data set's, for the variable the link names). Parts that are
 * missing keep the defaults; parts that are present but invalid keep them too and are listed in `problems`.
 */
export function decodeViewState(search: string, defaults: RenderParams): DecodedViewState {
  const q = new URLSearchParams(search);
  const problems: string[] = [];
  let viewMode: ViewMode = "side-by-side";
  if (!q.has("v")) return { params: defaults, viewMode, problems };
  if (q.get("v") !== String(URL_STATE_VERSION)) problems.push(PART_NAMES["v"]!);

  function part<T>(key: string, parse: (text: string) => T | undefined): T | undefined {
    const text = q.get(key);
    if (text === null) return undefined;
    const value = parse(text);
    if (value === undefined) problems.push(PART_NAMES[key] ?? key);
    return value;
  }
  const parsed =
    <S extends z.ZodType>(schema: S) =>
    (value: unknown) => {
      const r = schema.safeParse(value);
      return r.success ? r.data : undefined;
    };

  const mode = part("mode", (t) => (t === "super" ? "superimposed" : t === "side" ? "side-by-side" : undefined));
  if (mode) viewMode = mode;

  const colorNodes = part("tfc", (t) => parsed(TransferFunctionSchema.shape.colorNodes)(decoders.tfc(t)));
  const opacityNodes = part("tfo", (t) => parsed(TransferFunctionSchema.shape.opacityNodes)(decoders.tfo(t)));
  const samplingRate = part("rate", (t) => parsed(RenderParamsSchema.shape.samplingRate)(toNumber(t)));
  const lighting = part("light", (t) => parsed(LightingSchema)(decoders.light(t)));
  const cutting = part("cut", (t) => parsed(CuttingSchema)(decoders.cut(t)));
  const view = part("view", (t) => {
    const raw = decoders.view(t);
    const v = parsed(ViewSchema)(raw);
    // The schema normalizes the quaternion; one written from a unit quaternion is kept bit for bit.
    if (v && raw && Math.abs(Math.hypot(...(raw.rotation as number[])) - 1) < 1e-12)
      v.rotation = raw.rotation as typeof v.rotation;
    return v;
  });
  const isovalue = part("iso", (t) => {
    const x = toNumber(t);
    return Number.isFinite(x) ? x : undefined;
  });
  const axes = part("axes", (t) => (t === "1" ? true : t === "0" ? false : undefined));
  const background = part("bg", (t) => parsed(HexColorSchema)(`#${t}`));

  const params: RenderParams = {
    ...defaults,
    transferFunction: {
      colorNodes: colorNodes ?? defaults.transferFunction.colorNodes,
      opacityNodes: opacityNodes ?? defaults.transferFunction.opacityNodes,
    },
    samplingRate: samplingRate ?? defaults.samplingRate,
    lighting: lighting ?? defaults.lighting,
    cutting: cutting ?? defaults.cutting,
    view: view ?? defaults.view,
    isovalue: isovalue ?? defaults.isovalue,
    axes: axes ?? defaults.axes,
    background: background ?? defaults.background,
  };
  return { params, viewMode, problems };
}
