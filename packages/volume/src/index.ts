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

// Marching cubes: marchingCubes(volume, isovalue, options?) => { positions, normals, indices }. Positions are
// voxel index * spacing (add volume.origin for world space), normals point to lower values, shared vertices.
export type { IsosurfaceMesh } from "./marching-cubes/mesh-builder.ts";
export type { MarchingCubesOptions } from "./marching-cubes/marching-cubes.ts";
export { marchingCubes } from "./marching-cubes/marching-cubes.ts";
export { triangleCount, vertexCount } from "./marching-cubes/mesh-builder.ts";

// The browser mesh format (VVM1): quantized positions, octahedral normals, delta-varint indices.
export type { DecodedMesh, EncodedMeshInfo } from "./mesh/mesh-codec.ts";
export { MeshFormatError, decodeMesh, encodeMesh, readMeshInfo } from "./mesh/mesh-codec.ts";
export { encodePly } from "./mesh/ply.ts";

// Statistics for the transfer-function editor.
export type { Histogram } from "./stats/histogram.ts";
export { histogram, moments } from "./stats/histogram.ts";
export type { GradientStatistics } from "./stats/gradient.ts";
export { gradientStatistics } from "./stats/gradient.ts";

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
