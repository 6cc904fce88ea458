// Markdown (CommonMark, with tables and strikethrough) to HTML, before sanitizing. Raw HTML in the source stays text
// (`html: false`); links and images follow url-policy.ts. The sanitizer in sanitize.ts checks the result again, so
// a mistake here alone lets nothing through.
import MarkdownIt, { type Env } from "markdown-it";
import { mathPlugin } from "./math.ts";
import { isAllowedImage, isAllowedLink } from "./url-policy.ts";

/** What the renderer rules read while rendering one source. */
interface RenderEnv extends Env {
  imageBase?: string | undefined;
  /** Set between a refused link's open and close tokens (links do not nest in CommonMark). */
  refusedLink?: boolean;
}

export const REFUSED_IMAGE_TITLE = "Image not shown: only images uploaded to the course or https addresses are shown.";

function createMarkdown() {
  const md = new MarkdownIt("default", { html: false, linkify: true, typographer: false });
  md.use(mathPlugin);
  const escape = md.utils.escapeHtml;

  const renderToken = md.renderer.renderToken.bind(md.renderer);
  md.renderer.rules.link_open = (tokens, idx, options, env) => {
    const token = tokens[idx];
    if (token === undefined) return "";
    if (!isAllowedLink(String(token.attrGet("href") ?? ""))) {
      (env as RenderEnv).refusedLink = true;
      return "";
    }
    token.attrSet("target", "_blank");
    token.attrSet("rel", "noopener noreferrer");
    return renderToken(tokens, idx, options);
  };
  md.renderer.rules.link_close = (tokens, idx, options, env) => {
    const state = env as RenderEnv;
    if (state.refusedLink === true) {
      state.refusedLink = false;
      return "";
    }
    return renderToken(tokens, idx, options);
  };
  md.renderer.rules.image = (tokens, idx, options, env) => {
    const token = tokens[idx];
    if (token === undefined) return "";
    const alt = md.renderer.renderInlineAsText(token.children ?? [], options, env);
    const src = String(token.attrGet("src") ?? "");
    if (!isAllowedImage(src, (env as RenderEnv).imageBase)) {
      return `<span class="rich-text-refused-image" title="${escape(REFUSED_IMAGE_TITLE)}">${escape(alt)}</span>`;
    }
    const title = token.attrGet("title");
    const titleAttribute = title === null ? "" : ` title="${escape(String(title))}"`;
    // no-referrer: an https image's host does not learn which course page showed it.
    return `<img src="${escape(src)}" alt="${escape(alt)}"${titleAttribute} loading="lazy" referrerpolicy="no-referrer">`;
  };
  return md;
}

const markdown = createMarkdown();

/** The HTML markdown-it and KaTeX make of a source, NOT yet sanitized: use renderRichText (render.ts) for pages. */
export function markdownToHtml(source: string, imageBase: string | undefined): string {
  const env: RenderEnv = { imageBase };
  return markdown.render(source, env);
}
