// What the user dropped, made into one volume by packages/volume's openVolumeFiles (one file of any format, a
// detached header with its data file, a DICOM series, a zip), or, for a headerless raw file, the ranked guesses
// of its layout for the form (LocalRawForm.tsx) to confirm.
import { openVolumeFiles, type RawGuess, type Vec3, type Volume, type VoxelType } from "@volumevisual/volume";

export interface LocalFile {
  /** The name as dropped, with the folder path when a folder was picked ("series/IM0001"). */
  name: string;
  bytes: Uint8Array;
}

export interface RawLayout {
  dims: Vec3;
  type: VoxelType;
  endian: "little" | "big";
  spacing: Vec3;
  /** Bytes to skip before the voxels (0 when absent). */
  headerBytes?: number;
}

export type OpenedFiles =
  | { kind: "volume"; volume: Volume; name: string; notes: string[]; spacingUnit: "mm" | "unit" }
  | { kind: "needs-raw"; name: string; bytes: number; guesses: RawGuess[]; notes: string[] };

const baseName = (name: string) => name.split(/[\\/]/).pop() ?? name;

/** Opens what was dropped; `raw` is the layout the user confirmed for a headerless file. */
export async function openLocalFiles(files: LocalFile[], raw?: RawLayout): Promise<OpenedFiles> {
  const opened = await openVolumeFiles(files, raw ? { ...raw, headerBytes: raw.headerBytes ?? 0 } : {});
  if (opened.kind === "needs_raw_parameters")
    return {
      kind: "needs-raw",
      name: baseName(opened.file),
      bytes: opened.byteLength,
      guesses: opened.guesses,
      notes: opened.notes,
    };
  // DICOM and NIfTI give millimetres; the other formats' spacing has no stated unit.
  const spacingUnit = opened.format === "dicom" || opened.format === "nifti" ? "mm" : "unit";
  return { kind: "volume", volume: opened.volume, name: opened.name, notes: opened.notes, spacingUnit };
}
