// The isosurface pass: a triangle mesh from the data pipeline or from marching cubes, shaders/mesh.*.glsl, with
// the volume's cutting planes and the transfer function's color at the normalized isovalue.
import {
  BufferAttribute,
  BufferGeometry,
  DoubleSide,
  Matrix4,
  Mesh,
  Scene,
  Vector3,
  Vector4,
  type Camera,
  type IUniform,
  type WebGLRenderer,
} from "three";
import type { RenderParams } from "@volumevisual/quiz-schema";
import { clippedBox, meshToObject, type VolumeBox } from "../core/camera.ts";
import type { IsoMesh } from "../core/iso-mesh.ts";
import { transferColor } from "../core/transfer-table.ts";
import { meshProgram, type ShaderSources } from "../shaders/programs.ts";
import type { PanelFrame } from "./dvr-pass.ts";
import type { MaterialCache } from "./materials.ts";

export class MeshPass {
  readonly scene = new Scene();
  private readonly uniforms: Record<string, IUniform>;
  private mesh: Mesh | null = null;
  private readonly material;

  constructor(materials: MaterialCache, sources: ShaderSources) {
    this.uniforms = {
      uMeshToObject: { value: new Matrix4() },
      uObjectToClip: { value: new Matrix4() },
      uBoxMin: { value: new Vector3() },
      uBoxMax: { value: new Vector3() },
      uColor: { value: new Vector3() },
      uLightDir: { value: new Vector3() },
      uEye: { value: new Vector4() },
      uLight: { value: new Vector4() },
      uWrap: { value: 0 },
    };
    this.material = materials.get(meshProgram(sources), this.uniforms, (m) => {
      m.side = DoubleSide;
      m.depthTest = true;
      m.depthWrite = true;
    });
  }

  setMesh(mesh: IsoMesh | null): void {
    if (this.mesh) {
      this.scene.remove(this.mesh);
      this.mesh.geometry.dispose();
      this.mesh = null;
    }
    if (!mesh || mesh.indices.length === 0) return;
    const geometry = new BufferGeometry();
    geometry.setAttribute("position", new BufferAttribute(mesh.positions, 3));
    geometry.setAttribute("normal", new BufferAttribute(mesh.normals, 3));
    geometry.setIndex(new BufferAttribute(mesh.indices, 1));
    this.mesh = new Mesh(geometry, this.material);
    this.mesh.frustumCulled = false;
    this.scene.add(this.mesh);
  }

  get hasMesh(): boolean {
    return this.mesh !== null;
  }

  setParams(params: RenderParams, box: VolumeBox | null, valueRange: readonly [number, number] | null): void {
    const u = this.uniforms;
    const l = params.lighting;
    (u["uLight"]!.value as Vector4).set(l.ambient, l.diffuse, l.specular, l.shininess);
    u["uWrap"]!.value = l.contrast;
    if (box) {
      const clip = clippedBox(box, params.cutting);
      (u["uBoxMin"]!.value as Vector3).set(...clip.min);
      (u["uBoxMax"]!.value as Vector3).set(...clip.max);
      (u["uMeshToObject"]!.value as Matrix4).fromArray(meshToObject(box));
    }
    const [min, max] = valueRange ?? [0, 1];
    const v = max > min ? (params.isovalue - min) / (max - min) : 0;
    (u["uColor"]!.value as Vector3).set(...transferColor(params.transferFunction, v));
  }

  render(renderer: WebGLRenderer, camera: Camera, frame: PanelFrame): void {
    if (!this.mesh) return;
    const u = this.uniforms;
    (u["uObjectToClip"]!.value as Matrix4).fromArray(frame.camera.objectToClip);
    (u["uLightDir"]!.value as Vector3).set(...frame.camera.lightDirObject);
    (u["uEye"]!.value as Vector4).set(...frame.camera.eyeObject);
    renderer.render(this.scene, camera);
  }
}
