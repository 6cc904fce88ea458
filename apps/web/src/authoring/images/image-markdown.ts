// The Markdown that shows an image of the course: `![alt](url)`, with the alt text made safe to sit inside the
// brackets (an author's "]" would otherwise end it early and the rest would show as text).

/** Alt text inside `![...]`: brackets and backslashes escaped, line breaks and runs of spaces made one space. */
export function imageMarkdown(alt: string, url: string): string {
  const text = alt
    .replace(/\s+/g, " ")
    .trim()
    .replace(/[[\]\\]/g, "\\$&");
  return `![${text}](${url})`;
}
