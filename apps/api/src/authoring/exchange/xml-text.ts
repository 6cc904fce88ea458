// Text into XML 1.0: the five characters that must be escaped, and the control characters XML 1.0 cannot carry at
// all (a stray one would make the whole export unreadable), dropped.
// eslint-disable-next-line no-control-regex -- these are exactly the characters XML 1.0 forbids
const FORBIDDEN = /[\u0000-\u0008\u000B\u000C\u000E-\u001F\uFFFE\uFFFF]/g;

export const xmlChars = (text: string) => text.replace(FORBIDDEN, "");

/** Escaped for element content and attribute values alike. */
export function xmlEscape(text: string): string {
  return xmlChars(text)
    .replace(/&/g, "&amp;")
    .replace(/</g, "&lt;")
    .replace(/>/g, "&gt;")
    .replace(/"/g, "&quot;")
    .replace(/'/g, "&apos;");
}

/** A CDATA section holding `text` whatever it contains ("]]>" is split across two sections). */
export const cdata = (text: string) => `<![CDATA[${xmlChars(text).replace(/]]>/g, "]]]]><![CDATA[>")}]]>`;

/** A comment saying `text` (a comment's content is not escaped, and may hold no "--"). */
export const xmlComment = (text: string) =>
  `<!-- ${xmlChars(text)
    .replace(/-(?=-)/g, "- ")
    .replace(/-$/, "- ")} -->`;
