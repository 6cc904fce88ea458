// How a group looks in the plots: a color and a shape each, so that groups stay apart without color vision.
export const GROUP_MARKS = [
  { color: "#5cc8ff", shape: "circle" },
  { color: "#ffb86b", shape: "square" },
  { color: "#63d297", shape: "diamond" },
  { color: "#e58cff", shape: "triangle" },
  { color: "#ff7b7b", shape: "cross" },
] as const;

export const groupMark = (i: number) => GROUP_MARKS[i % GROUP_MARKS.length]!;

/** An SVG path for `shape` centred on (x, y), about 2r across. */
export function markPath(shape: (typeof GROUP_MARKS)[number]["shape"], x: number, y: number, r: number): string {
  switch (shape) {
    case "circle":
      return `M${x - r},${y}a${r},${r} 0 1,0 ${2 * r},0a${r},${r} 0 1,0 ${-2 * r},0`;
    case "square":
      return `M${x - r},${y - r}h${2 * r}v${2 * r}h${-2 * r}z`;
    case "diamond":
      return `M${x},${y - r * 1.3}l${r * 1.3},${r * 1.3}l${-r * 1.3},${r * 1.3}l${-r * 1.3},${-r * 1.3}z`;
    case "triangle":
      return `M${x},${y - r * 1.2}l${r * 1.2},${r * 2}h${-r * 2.4}z`;
    case "cross":
      return `M${x - r},${y - r}l${2 * r},${2 * r}m0,${-2 * r}l${-2 * r},${2 * r}`;
  }
}
