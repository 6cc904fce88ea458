// The axes triad (RenderParams.axes), drawn over either panel with depth testing against what the panel drew.
import {
  BufferAttribute,
  BufferGeometry,
  LineSegments,
  Matrix4,
  Scene,
  Vector2,
  type Camera,
  type IUniform,
  type WebGLRenderer,
} from "three";
import { axesGeometry } from "../core/axes-geometry.ts";
import type { VolumeBox } from "../core/camera.ts";
import { axesProgram, type ShaderSources } from "../shaders/programs.ts";
import type { PanelFrame } from "./dvr-pass.ts";
import type { MaterialCache } from "./materials.ts";

export class AxesPass {
  readonly scene = new Scene();
  private readonly uniforms: Record<string, IUniform> = {
    uObjectToClip: { value: new Matrix4() },
    uViewportSize: { value: new Vector2() },
  };
  private lines: LineSegments | null = null;
  private readonly material;

  constructor(materials: MaterialCache, sources: ShaderSources) {
    this.material = materials.get(axesProgram(sources), this.uniforms, (m) => {
      m.depthTest = true;
      m.depthWrite = true;
    });
  }

  setBox(box: VolumeBox | null): void {
    if (this.lines) {
      this.scene.remove(this.lines);
      this.lines.geometry.dispose();
      this.lines = null;
    }
    if (!box) return;
    const g = axesGeometry(box);
    const geometry = new BufferGeometry();
    geometry.setAttribute("position", new BufferAttribute(g.positions, 3));
    geometry.setAttribute("offset", new BufferAttribute(g.offsets, 2));
    geometry.setAttribute("color", new BufferAttribute(g.colors, 3));
    this.lines = new LineSegments(geometry, this.material);
    this.lines.frustumCulled = false;
    this.lines.renderOrder = 1;
    this.scene.add(this.lines);
  }

  render(renderer: WebGLRenderer, camera: Camera, frame: PanelFrame, pixelRatio: number): void {
    if (!this.lines) return;
    (this.uniforms["uObjectToClip"]!.value as Matrix4).fromArray(frame.camera.objectToClip);
    (this.uniforms["uViewportSize"]!.value as Vector2).set(frame.width / pixelRatio, frame.height / pixelRatio);
    renderer.render(this.scene, camera);
  }
}
