// XML checks for the exchange tests: libxml2 (compiled to WebAssembly, xmllint-wasm) for well-formedness and XSD
// validation, and a real parser (fast-xml-parser) to assert the structure element by element.
import { readFileSync } from "node:fs";
import { XMLParser } from "fast-xml-parser";
import { validateXML } from "xmllint-wasm";

/** libxml2's verdict on a document: against `xsd` (file names of this folder's parent), or well-formedness alone. */
export async function xmllint(xml: string, xsd?: string): Promise<string[]> {
  const schema = xsd ? [{ fileName: xsd, contents: readFileSync(new URL(`../${xsd}`, import.meta.url), "utf8") }] : [];
  const result = await validateXML({
    xml: [{ fileName: "export.xml", contents: xml }],
    ...(schema.length ? { schema } : { normalization: "format" as const }),
  });
  return result.errors.map((e) => e.message);
}

const parser = new XMLParser({
  ignoreAttributes: false,
  attributeNamePrefix: "@",
  preserveOrder: true,
  cdataPropName: "#cdata",
  parseTagValue: false,
  parseAttributeValue: false,
  trimValues: false,
});

/** An element as the tests read it: its name, attributes, children and text. */
export interface El {
  name: string;
  attrs: Record<string, string>;
  children: El[];
  text: string;
}

type Raw = Record<string, unknown> & { ":@"?: Record<string, string> };

function toEl(raw: Raw): El | null {
  const name = Object.keys(raw).find((k) => k !== ":@");
  if (!name || name === "#text" || name === "#cdata" || name === "#comment" || name.startsWith("?")) return null;
  const kids = (raw[name] as Raw[]) ?? [];
  const attrs = Object.fromEntries(Object.entries(raw[":@"] ?? {}).map(([k, v]) => [k.slice(1), String(v)]));
  const text = kids
    .map((k) =>
      "#text" in k
        ? String(k["#text"])
        : "#cdata" in k
          ? (k["#cdata"] as { "#text": string }[]).map((c) => c["#text"]).join("")
          : "",
    )
    .join("");
  return { name, attrs, children: kids.map(toEl).filter((e): e is El => e !== null), text };
}

/** The document's root element. */
export function parseXml(xml: string): El {
  const roots = (parser.parse(xml) as Raw[]).map(toEl).filter((e): e is El => e !== null);
  if (roots.length !== 1) throw new Error(`expected one root element, got ${roots.length}`);
  return roots[0]!;
}

export const child = (el: El, name: string): El => {
  const found = el.children.find((c) => c.name === name);
  if (!found) throw new Error(`<${el.name}> has no <${name}>: ${el.children.map((c) => c.name).join(", ")}`);
  return found;
};
export const children = (el: El, name: string): El[] => el.children.filter((c) => c.name === name);
export const names = (el: El): string[] => el.children.map((c) => c.name);
