// Deliberately broken copies of the shader sources, for the image tests' negative controls (e2e/tests/renderer/
// negative-controls.spec.ts): a shader with a known bug must fail the limits the shipped one passes. Kept apart from
// programs.ts, which imports the .glsl files, so that Node code can name a patch without a bundler.
import type { ShaderChunks } from "./assemble.ts";

/** One textual change to a shader or chunk: `find` must occur exactly once in `file`. */
export interface ShaderPatch {
  /** A shader (`dvr.frag`) or a chunk (`ray`). */
  file: string;
  find: string;
  replace: string;
}

/**
 * A copy of `sources` with each patch applied. A patch whose text is not found exactly once throws, so a negative
 * control cannot silently stop injecting its bug when the shader changes.
 */
export function patchShaderSources<T extends { shaders: Readonly<Record<string, string>>; chunks: ShaderChunks }>(
  sources: T,
  patches: readonly ShaderPatch[],
): T {
  const shaders: Record<string, string> = { ...sources.shaders };
  const chunks: Record<string, string> = { ...sources.chunks };
  for (const { file, find, replace } of patches) {
    const texts = file in shaders ? shaders : file in chunks ? chunks : null;
    if (!texts) throw new RangeError(`no shader or chunk "${file}" to patch`);
    const text = texts[file]!;
    const at = text.indexOf(find);
    if (at < 0 || text.indexOf(find, at + 1) >= 0)
      throw new RangeError(`"${find}" occurs ${at < 0 ? "nowhere" : "more than once"} in ${file}`);
    texts[file] = text.slice(0, at) + replace + text.slice(at + find.length);
  }
  return { ...sources, shaders, chunks };
}
