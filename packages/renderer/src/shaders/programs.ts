// The renderer's shader programs and their variants: each program's sources assembled from the .glsl files, with
// the constants the TypeScript side uses passed in as #defines so that GPU and CPU reference cannot drift apart.
import { BLOCK_SIZE } from "../core/empty-space.ts";
import { GRADIENT_FULL_NORMAL } from "../core/lighting.ts";
import { MIN_DIRECTION } from "../core/rays.ts";
import { EARLY_TERMINATION_ALPHA } from "../core/sampling.ts";
import { TRANSFER_TABLE_SIZE } from "../core/transfer-table.ts";
import { assembleShader, variantId, type AssembledShader, type DefineValue, type ShaderChunks } from "./assemble.ts";
import { CHUNKS, SHADERS, type ShaderName } from "./index.ts";

const CONSTANTS = {
  BLOCK_SIZE,
  EARLY_TERMINATION_ALPHA,
  GRADIENT_FULL_NORMAL,
  MIN_DIRECTION,
  TF_SIZE: TRANSFER_TABLE_SIZE,
};

/** The .glsl texts programs are assembled from. */
export interface ShaderSources {
  readonly shaders: Readonly<Record<ShaderName, string>>;
  readonly chunks: ShaderChunks;
}

/** The shipped shaders: what every viewer draws with, unless a test asks for a deliberately broken copy. */
export const SHIPPED_SHADERS: ShaderSources = { shaders: SHADERS, chunks: CHUNKS };

/** What selects a DVR program variant; everything else is a uniform. */
export interface DvrVariant {
  lighting: boolean;
  jitter: boolean;
  skipEmpty: boolean;
  /** Superimposed panels: rays stop at the opaque isosurface drawn first (its depth in uSurfaceDepth). */
  surface?: boolean;
}

export interface ProgramSource {
  name: string;
  id: string;
  vertex: AssembledShader;
  fragment: AssembledShader;
}

function program(
  name: string,
  vert: ShaderName,
  frag: ShaderName,
  key: Record<string, DefineValue>,
  { shaders, chunks }: ShaderSources,
): ProgramSource {
  const defines = { ...CONSTANTS, ...key };
  return {
    name,
    id: `${name}|${variantId(key)}`,
    vertex: assembleShader(vert, shaders[vert], chunks, defines),
    fragment: assembleShader(frag, shaders[frag], chunks, defines),
  };
}

export function dvrProgram(v: DvrVariant, sources = SHIPPED_SHADERS): ProgramSource {
  const key = { LIGHTING: v.lighting, JITTER: v.jitter, SKIP_EMPTY: v.skipEmpty, SURFACE: v.surface ?? false };
  return program("dvr", "box.vert", "dvr.frag", key, sources);
}

export function meshProgram(sources = SHIPPED_SHADERS): ProgramSource {
  return program("isosurface", "mesh.vert", "mesh.frag", {}, sources);
}

export function axesProgram(sources = SHIPPED_SHADERS): ProgramSource {
  return program("axes", "axes.vert", "axes.frag", {}, sources);
}
