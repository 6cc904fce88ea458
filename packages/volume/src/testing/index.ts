// "@volumevisual/volume/testing": generated files for other workspaces' tests (the browser import path's unit and
// e2e tests): the named broken drops, the DICOM writer and the small sample volumes. Not for production code.
export type { BrokenDrop } from "./broken-files.ts";
export { brokenVolumeFiles } from "./broken-files.ts";
export type { DicomSeriesSpec, DicomSliceSpec } from "./dicom-writer.ts";
export { writeDicomSeries, writeDicomSlice } from "./dicom-writer.ts";
export { niftiFile, nrrdFile, sampleVolume } from "./fixtures.ts";
export { phantomValues } from "./phantom.ts";
