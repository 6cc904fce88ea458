// The direct volume rendering pass: the clipped box's back faces, shaders/dvr.frag.glsl casting the rays. Uniform
// objects are made once and updated in place; only a change of variant (lighting, jitter, skipping) swaps the
// material. A superimposed panel renders with the SURFACE variant of the same key, ending rays at the isosurface.
import {
  BackSide,
  BufferAttribute,
  BufferGeometry,
  type Camera,
  CustomBlending,
  Matrix4,
  Mesh,
  OneFactor,
  OneMinusSrcAlphaFactor,
  Scene,
  Vector2,
  Vector3,
  Vector4,
  type Data3DTexture,
  type DataTexture,
  type IUniform,
  type RawShaderMaterial,
  type Texture,
  type WebGLRenderer,
} from "three";
import type { RenderParams } from "@volumevisual/quiz-schema";
import { clippedBox, objectToIndex, type CameraMatrices, type VolumeBox } from "../core/camera.ts";
import { stepLength } from "../core/sampling.ts";
import type { VolumeEncoding } from "../core/volume-encoding.ts";
import { dvrProgram, type DvrVariant, type ShaderSources } from "../shaders/programs.ts";
import type { MaterialCache } from "./materials.ts";

/** The cube [0, 1]^3 as 12 triangles, wound counter-clockwise seen from outside. */
function unitCube(): BufferGeometry {
  const corners = [0, 1, 2, 3, 4, 5, 6, 7].map((i) => [i & 1, (i >> 1) & 1, (i >> 2) & 1]);
  const faces = [
    [0, 2, 3, 1], // z = 0
    [4, 5, 7, 6], // z = 1
    [0, 1, 5, 4], // y = 0
    [2, 6, 7, 3], // y = 1
    [0, 4, 6, 2], // x = 0
    [1, 3, 7, 5], // x = 1
  ];
  const index = faces.flatMap(([a, b, c, d]) => [a!, b!, c!, a!, c!, d!]);
  const geometry = new BufferGeometry();
  geometry.setAttribute("position", new BufferAttribute(Float32Array.from(corners.flat()), 3));
  geometry.setIndex(index);
  return geometry;
}

export interface PanelFrame {
  /** The panel's viewport in device pixels, from the canvas's lower-left corner. */
  x: number;
  y: number;
  width: number;
  height: number;
  camera: CameraMatrices;
}

export interface VolumeState {
  box: VolumeBox;
  encoding: VolumeEncoding;
  texture: Data3DTexture;
  occupancy: Data3DTexture | null;
}

export class DvrPass {
  readonly scene = new Scene();
  private readonly mesh: Mesh;
  private readonly uniforms: Record<string, IUniform>;
  private variant: DvrVariant = { lighting: false, jitter: false, skipEmpty: false };
  private plain: RawShaderMaterial;
  private surfaced: RawShaderMaterial | null = null;

  constructor(
    private readonly materials: MaterialCache,
    transfer: DataTexture,
    private readonly sources: ShaderSources,
  ) {
    const geometry = unitCube();
    this.uniforms = {
      uClipToObject: { value: new Matrix4() },
      uObjectToClip: { value: new Matrix4() },
      uViewport: { value: new Vector4() },
      uBoxMin: { value: new Vector3() },
      uBoxMax: { value: new Vector3() },
      uToIndexScale: { value: new Vector3() },
      uToIndexOffset: { value: new Vector3() },
      uStep: { value: 1 },
      uLightDir: { value: new Vector3() },
      uVolume: { value: null },
      uValueMap: { value: new Vector2() },
      uInvDims: { value: new Vector3() },
      uTransfer: { value: transfer },
      uGradientScale: { value: new Vector3() },
      uLight: { value: new Vector4() },
      uWrap: { value: 0 },
      uJitterSeed: { value: 0 },
      uOccupancy: { value: null },
      uBlocks: { value: new Vector3() },
      uSurfaceDepth: { value: null },
    };
    this.plain = this.material(this.variant);
    this.mesh = new Mesh(geometry, this.plain);
    this.mesh.frustumCulled = false;
    this.mesh.renderOrder = 0;
    this.scene.add(this.mesh);
  }

  private material(variant: DvrVariant) {
    return this.materials.get(dvrProgram(variant, this.sources), this.uniforms, (m) => {
      m.blending = CustomBlending;
      m.blendSrc = m.blendSrcAlpha = OneFactor;
      m.blendDst = m.blendDstAlpha = OneMinusSrcAlphaFactor;
      // Over a surface the ray already ends at it, so the volume composites over it without a depth test.
      m.depthTest = !variant.surface;
      m.depthWrite = !variant.surface;
      m.side = BackSide;
    });
  }

  setVolume(volume: VolumeState | null): void {
    const u = this.uniforms;
    u["uVolume"]!.value = volume?.texture ?? null;
    u["uOccupancy"]!.value = volume?.occupancy ?? null;
    if (!volume) return;
    const { box, encoding } = volume;
    (u["uValueMap"]!.value as Vector2).set(encoding.valueScale, encoding.valueOffset);
    (u["uInvDims"]!.value as Vector3).set(1 / box.dims[0], 1 / box.dims[1], 1 / box.dims[2]);
    const idx = objectToIndex(box);
    (u["uToIndexScale"]!.value as Vector3).set(...idx.scale);
    (u["uToIndexOffset"]!.value as Vector3).set(...idx.offset);
    const min = Math.min(...box.spacing);
    (u["uGradientScale"]!.value as Vector3).set(
      ...(box.spacing.map((s) => (0.5 * min) / s) as [number, number, number]),
    );
    if (volume.occupancy) {
      const img = volume.occupancy.image as { width: number; height: number; depth: number };
      (u["uBlocks"]!.value as Vector3).set(img.width, img.height, img.depth);
    }
  }

  setParams(params: RenderParams, box: VolumeBox | null, options: { jitterSeed: number | null; skipEmpty: boolean }) {
    const u = this.uniforms;
    const l = params.lighting;
    (u["uLight"]!.value as Vector4).set(l.ambient, l.diffuse, l.specular, l.shininess);
    u["uWrap"]!.value = l.contrast;
    u["uJitterSeed"]!.value = options.jitterSeed ?? 0;
    if (box) {
      const clip = clippedBox(box, params.cutting);
      (u["uBoxMin"]!.value as Vector3).set(...clip.min);
      (u["uBoxMax"]!.value as Vector3).set(...clip.max);
      u["uStep"]!.value = stepLength(box, params.samplingRate);
    }
    const next: DvrVariant = {
      lighting: l.enabled,
      jitter: options.jitterSeed !== null,
      skipEmpty: options.skipEmpty && u["uOccupancy"]!.value !== null,
    };
    if (
      next.lighting !== this.variant.lighting ||
      next.jitter !== this.variant.jitter ||
      next.skipEmpty !== this.variant.skipEmpty
    ) {
      this.variant = next;
      this.plain = this.material(next);
      this.surfaced = null;
      this.mesh.material = this.plain;
    }
  }

  get ready(): boolean {
    return this.uniforms["uVolume"]!.value !== null;
  }

  /** Draws the volume; with `surfaceDepth` (the isosurface's depth, drawn into the panel first) rays end there. */
  render(renderer: WebGLRenderer, camera: Camera, frame: PanelFrame, surfaceDepth: Texture | null = null): void {
    const u = this.uniforms;
    u["uSurfaceDepth"]!.value = surfaceDepth;
    if (surfaceDepth) this.surfaced ??= this.material({ ...this.variant, surface: true });
    this.mesh.material = surfaceDepth ? this.surfaced! : this.plain;
    (u["uClipToObject"]!.value as Matrix4).fromArray(frame.camera.clipToObject);
    (u["uObjectToClip"]!.value as Matrix4).fromArray(frame.camera.objectToClip);
    (u["uViewport"]!.value as Vector4).set(frame.x, frame.y, frame.width, frame.height);
    (u["uLightDir"]!.value as Vector3).set(...frame.camera.lightDirObject);
    renderer.render(this.scene, camera);
  }
}
