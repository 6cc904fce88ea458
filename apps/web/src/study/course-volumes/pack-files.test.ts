// The share panel's single-pick warning and the one file it uploads for a single pick.
import { describe, expect, it } from "vitest";
import { missingPartner, pickedName, uploadFileOf } from "./pack-files.ts";

const file = (name: string) => new File([new Uint8Array([1, 2, 3])], name);

describe("the files picked to share", () => {
  it("warns about a lone detached header, naming the data file it needs, and nothing else", () => {
    expect(missingPartner([file("head.nhdr")])).toBe(
      "head.nhdr is a header that keeps its voxels in a separate file: choose it together with its data file (.raw), or choose the folder.",
    );
    expect(missingPartner([file("brain.HDR")])).toContain("its data file (.img)");
    expect(missingPartner([file("ct.mhd")])).toContain("its data file (.raw)");
    expect(missingPartner([file("head.nhdr"), file("head.raw")])).toBeNull();
    expect(missingPartner([file("head.nrrd")])).toBeNull();
    expect(missingPartner([])).toBeNull();
  });

  it("uploads a single pick as it is, and names a folder's file by its path", async () => {
    const one = file("ball.nrrd");
    expect(await uploadFileOf([one])).toBe(one);
    const inFolder = Object.assign(file("IM0001.dcm"), { webkitRelativePath: "series/IM0001.dcm" });
    expect([pickedName(inFolder), pickedName(one)]).toEqual(["series/IM0001.dcm", "ball.nrrd"]);
  });
});
