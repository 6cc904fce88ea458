// TeX in rich text: `$...$` inline and `$$...$$` display, handed to KaTeX (docs/rich-text.md, "Math"). A small rule
// of our own rather than a markdown-it math plugin: the maintained ones pin an older KaTeX (a second copy in the
// bundle) or print KaTeX's bare error; here a bad formula shows its source and the reason, where it stands.
import katex from "katex";
import type { MarkdownIt, StateBlock, StateInline } from "markdown-it";

const DOLLAR = 0x24;
const BACKSLASH = 0x5c;

// trust: false keeps \href, \url, \includegraphics and \html* from producing links, images, classes or styles;
// maxSize caps every size the author types (\rule, \kern) so a formula cannot cover the page; maxExpand stops
// macros that expand without end.
const KATEX_OPTIONS = { throwOnError: true, trust: false, strict: "ignore", maxSize: 20, maxExpand: 1000 } as const;

/** KaTeX's markup for one formula, or an inline error showing the TeX and what is wrong with it. */
export function renderTex(tex: string, displayMode: boolean, escapeHtml: (text: string) => string): string {
  try {
    return katex.renderToString(tex, { ...KATEX_OPTIONS, displayMode });
  } catch (error) {
    const reason = error instanceof katex.ParseError ? error.rawMessage : String(error);
    return (
      `<span class="rich-text-math-error"><code>${escapeHtml(tex)}</code> ` +
      `<span class="rich-text-math-error-reason">(TeX error: ${escapeHtml(reason)})</span></span>`
    );
  }
}

function isEscaped(src: string, pos: number): boolean {
  let backslashes = 0;
  for (let at = pos - 1; at >= 0 && src.charCodeAt(at) === BACKSLASH; at--) backslashes++;
  return backslashes % 2 === 1;
}

const isSpace = (code: number) => code === 0x20 || code === 0x09 || code === 0x0a;
const isDigit = (code: number) => code >= 0x30 && code <= 0x39;

/**
 * `$$tex$$` (display) or `$tex$` (inline) inside a paragraph. As in Pandoc, an inline formula opens on a `$` not
 * followed by a space and closes on a `$` not preceded by one and not followed by a digit, so "$5 and $10" stays text.
 */
function mathInline(state: StateInline, silent: boolean): boolean {
  const { src, pos, posMax } = state;
  if (src.charCodeAt(pos) !== DOLLAR) return false;
  const display = src.charCodeAt(pos + 1) === DOLLAR;
  const open = display ? 2 : 1;
  if (!display && (pos + 1 >= posMax || isSpace(src.charCodeAt(pos + 1)))) return false;
  let close = -1;
  for (let at = src.indexOf("$", pos + open); at !== -1 && at + open <= posMax; at = src.indexOf("$", at + 1)) {
    if (isEscaped(src, at)) continue;
    if (display) {
      if (src.charCodeAt(at + 1) !== DOLLAR) continue;
      if (at > pos + open) close = at;
      break;
    }
    if (!isSpace(src.charCodeAt(at - 1)) && !isDigit(src.charCodeAt(at + 1))) {
      close = at;
      break;
    }
  }
  if (close === -1) return false;
  if (!silent) {
    const token = state.push(display ? "math_inline_display" : "math_inline", "math", 0);
    token.content = src.slice(pos + open, close);
    token.markup = display ? "$$" : "$";
  }
  state.pos = close + open;
  return true;
}

const at = (values: number[], index: number) => values[index] ?? 0;

/** A `$$` block: from a line starting with `$$` to the line ending with `$$` (the same line for a one-liner). */
function mathBlock(state: StateBlock, startLine: number, endLine: number, silent: boolean): boolean {
  const start = at(state.bMarks, startLine) + at(state.tShift, startLine);
  const firstEnd = at(state.eMarks, startLine);
  if (at(state.sCount, startLine) - state.blkIndent >= 4) return false;
  if (!state.src.startsWith("$$", start)) return false;
  const first = state.src.slice(start + 2, firstEnd).trimEnd();
  let content: string;
  let lastLine = startLine;
  if (first.endsWith("$$") && first.length >= 2 && !isEscaped(first, first.length - 2)) {
    content = first.slice(0, -2);
  } else {
    const lines = [first];
    let closed = false;
    for (let line = startLine + 1; line < endLine; line++) {
      const text = state.src.slice(at(state.bMarks, line) + at(state.tShift, line), at(state.eMarks, line)).trimEnd();
      if (at(state.sCount, line) < state.blkIndent) break;
      if (text.endsWith("$$") && !isEscaped(text, text.length - 2)) {
        lines.push(text.slice(0, -2));
        lastLine = line;
        closed = true;
        break;
      }
      lines.push(text);
    }
    if (!closed) return false;
    content = lines.join("\n");
  }
  if (content.trim() === "") return false;
  if (silent) return true;
  const token = state.push("math_block", "math", 0);
  token.block = true;
  token.content = content;
  token.markup = "$$";
  token.map = [startLine, lastLine + 1];
  state.line = lastLine + 1;
  return true;
}

/** Adds the math rules and their rendering to a markdown-it instance. */
export function mathPlugin(md: MarkdownIt): void {
  const escape = md.utils.escapeHtml;
  md.inline.ruler.after("escape", "math_inline", mathInline);
  md.block.ruler.before("fence", "math_block", mathBlock, { alt: ["paragraph", "reference", "blockquote", "list"] });
  md.renderer.rules.math_inline = (tokens, idx) => renderTex(tokens[idx]?.content ?? "", false, escape);
  md.renderer.rules.math_inline_display = (tokens, idx) => renderTex(tokens[idx]?.content ?? "", true, escape);
  md.renderer.rules.math_block = (tokens, idx) =>
    `<div class="rich-text-math-display">${renderTex(tokens[idx]?.content ?? "", true, escape)}</div>\n`;
}
