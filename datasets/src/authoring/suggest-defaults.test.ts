// The importer's suggested defaults, pinned on a shipped volume as they were before the transfer function moved to
// packages/volume (suggest-transfer-function.ts, which the browser's own volumes share): layers at the similarity
// map's representatives, the isovalue at the opaque inner one, the three-quarter view.
import { histogram, suggestTransferFunction, transferLevels } from "@volumevisual/volume";
import { describe, expect, it } from "vitest";
import { loadCatalogue } from "../catalogue.ts";
import { loadDatasetVolume } from "../load-volume.ts";
import { cataloguePaths } from "../paths.ts";
import { suggestDefaults } from "./suggest-defaults.ts";

describe("suggested defaults of an imported volume", () => {
  it("are the nucleon's as before: background to 0.1016, a faint layer at 0.2891, opaque from 0.6172", async () => {
    const volume = await loadDatasetVolume(await loadCatalogue(cataloguePaths()), "nucleon");
    const d = await suggestDefaults(volume, "medical");
    expect(d.transferFunction).toEqual({
      colorNodes: [
        { value: 0, color: "#3a0c0c" },
        { value: 0.1016, color: "#6b2414" },
        { value: 0.2891, color: "#b5572c" },
        { value: 0.6172, color: "#e0b070" },
        { value: 1, color: "#f7ecd8" },
      ],
      opacityNodes: [
        { value: 0, opacity: 0 },
        { value: 0.1016, opacity: 0 },
        { value: 0.2891, opacity: 0.015 },
        { value: 0.5372, opacity: 0.02 },
        { value: 0.6172, opacity: 0.3 },
        { value: 1, opacity: 0.5 },
      ],
    });
    expect(d.isovalue).toBe(157.383);
    expect(d.view).toEqual({
      rotation: [0.167731, -0.254887, 0.044943, 0.951251],
      translateX: 0,
      translateY: 0,
      scale: 1.4,
      projection: "perspective",
    });
    // Without the similarity map's representatives (the browser path at open) only the layers move.
    const alone = suggestTransferFunction(transferLevels(histogram(volume, 256).counts), "medical");
    expect(alone.opacityNodes.map((n) => n.value)).toEqual([0, 0.1016, 0.3262, 0.5831, 0.6631, 1]);
  });
});
