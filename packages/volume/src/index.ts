// @volumevisual/volume: pure TypeScript volume data for Node and browser workers. Node-only helpers live in
// "@volumevisual/volume/node". One public name a line.

// The shared in-memory volume.
export type { Vec3, Volume, VoxelArray, VoxelType } from "./volume.ts";
export { BYTES_PER_VOXEL, VOXEL_TYPES, createVolume, valueRange, voxelArray, voxelCount } from "./volume.ts";

// Typed errors: `code` is one of VOLUME_ERROR_CODES, `message` says what is wrong ("NRRD: sizes ... need ...").
export type { VolumeErrorCode } from "./errors.ts";
export { VOLUME_ERROR_CODES, VolumeError, isVolumeError } from "./errors.ts";

// Importers: importVolume(bytes, fileName, options?) => Promise<Volume>, format from the name and magic bytes.
export type { ImportOptions, VolumeFormat } from "./formats/options.ts";
export { VOLUME_FORMATS } from "./formats/options.ts";
export { detectFormat, importVolume } from "./formats/import.ts";
export { layoutFromFileName } from "./formats/raw.ts";
export type { RawGuess, RawNameHints } from "./formats/raw-guesses.ts";
export { guessRawLayouts, rawNameHints } from "./formats/raw-guesses.ts";

// DICOM series (through dicom-parser): readDicomSeries(files) => { volume, series, ignoredSeries, ignoredFiles,
// notes }; importDicomSeries(files) => Volume. Slices ordered by position on the slice normal, rescale applied.
export type { DicomSeriesOptions, DicomSeriesResult, DicomSeriesSummary } from "./dicom/import-series.ts";
export { importDicomSeries, readDicomSeries } from "./dicom/import-series.ts";
export { isDicom } from "./dicom/dicom-file.ts";
export { transferSyntaxName } from "./dicom/transfer-syntaxes.ts";

// Whatever a user dropped: openVolumeFiles(files, options?) => { kind: "volume", ... } or
// { kind: "needs_raw_parameters", guesses }. Zips are unpacked (fflate) after their declared sizes are checked.
export type { NamedBytes } from "./files/named-bytes.ts";
export type { OpenFilesOptions, OpenedVolumeFiles } from "./files/open-files.ts";
export { openVolumeFiles } from "./files/open-files.ts";
export type { UnzipLimits } from "./files/zip.ts";
export { isZip, unzipFiles } from "./files/zip.ts";
// Packing several files into one zip (the share upload): packVolumeFiles(files, { level }) => zip bytes, the same
// for the same files; packedName(names) => "series.zip". openVolumeFiles reads the zip back.
export type { PackableFile, PackOptions } from "./files/pack.ts";
export { packedName, packVolumeFiles } from "./files/pack.ts";

// Marching cubes: marchingCubes(volume, isovalue, options?) => { positions, normals, indices }. Positions are
// voxel index * spacing (add volume.origin for world space), normals point to lower values, shared vertices.
export type { IsosurfaceMesh } from "./marching-cubes/mesh-builder.ts";
export type { MarchingCubesOptions } from "./marching-cubes/marching-cubes.ts";
export { marchingCubes } from "./marching-cubes/marching-cubes.ts";
export { triangleCount, vertexCount } from "./marching-cubes/mesh-builder.ts";

// The browser mesh format (VVM1): quantized positions, octahedral normals, delta-varint indices.
export type { DecodedMesh, EncodedMeshInfo } from "./mesh/mesh-codec.ts";
export { MeshFormatError, decodeMesh, encodeMesh, readMeshInfo } from "./mesh/mesh-codec.ts";
// The mesh format on the wire (VVM2): meshoptimizer's vertex and index codecs over quantized positions and normals.
export { decodeCompressedMesh, encodeCompressedMesh, readCompressedMeshInfo } from "./mesh/compressed-mesh.ts";
// A large mesh's coarse level of detail (meshoptimizer's simplifier), shown while the full mesh streams in.
export { COARSE_TRIANGLE_BUDGET, simplifyMesh, type CoarseMesh } from "./mesh/coarse-mesh.ts";
export { encodePly } from "./mesh/ply.ts";

// Statistics for the transfer-function editor.
export type { Histogram } from "./stats/histogram.ts";
export { histogram, moments } from "./stats/histogram.ts";
export type { GradientStatistics } from "./stats/gradient.ts";
export { gradientStatistics } from "./stats/gradient.ts";
// The one starting transfer function of an untuned volume, for catalogue entries and the browser's own volumes.
export type { SuggestedTransferFunction, SuggestionDomain, TransferLevels } from "./stats/suggest-transfer-function.ts";
export { backgroundCutoff, suggestTransferFunction, transferLevels } from "./stats/suggest-transfer-function.ts";

// Isosurface similarity maps and representative isovalues (docs/similarity-maps.md).
export type { SimilarityMap, SimilarityMapOptions, SimilarityRunner } from "./similarity/similarity-map.ts";
export { computeSimilarityMap, inlineRunner } from "./similarity/similarity-map.ts";
export type { RepresentativeOptions, Selection } from "./similarity/representatives.ts";
export { DEFAULT_REPRESENTATIVES, selectRepresentatives } from "./similarity/representatives.ts";
export type {
  FieldsResult,
  FieldsTask,
  PairsResult,
  PairsTask,
  SimilarityResult,
  SimilarityTask,
} from "./similarity/tasks.ts";
export { SIMILARITY_BINS, runSimilarityTask } from "./similarity/tasks.ts";
export { DEFAULT_MAX_BLOCKS, sampleIsovalues } from "./similarity/blocks.ts";
export { similarityMapPng, viridis } from "./similarity/map-image.ts";
export { encodePng } from "./io/png.ts";

// Writing volumes.
export type { NrrdWriteOptions } from "./formats/nrrd-write.ts";
export { encodeNrrd, nrrdHeader } from "./formats/nrrd-write.ts";
export { parseNrrdHeader } from "./formats/nrrd.ts";
