// Benchmark page: the same volume, transfer function, view and sample distance drawn by our viewer and by vtk.js's
// volume mapper in one Chromium, each frame timed to completion (a pixel read back forces the GPU to finish).
import "@kitware/vtk.js/Rendering/Profiles/Volume";
import vtkDataArray from "@kitware/vtk.js/Common/Core/DataArray";
import vtkImageData from "@kitware/vtk.js/Common/DataModel/ImageData";
import vtkPiecewiseFunction from "@kitware/vtk.js/Common/DataModel/PiecewiseFunction";
import vtkColorTransferFunction from "@kitware/vtk.js/Rendering/Core/ColorTransferFunction";
import vtkRenderWindow from "@kitware/vtk.js/Rendering/Core/RenderWindow";
import vtkRenderWindowInteractor from "@kitware/vtk.js/Rendering/Core/RenderWindowInteractor";
import vtkRenderer from "@kitware/vtk.js/Rendering/Core/Renderer";
import vtkVolume from "@kitware/vtk.js/Rendering/Core/Volume";
import vtkVolumeMapper from "@kitware/vtk.js/Rendering/Core/VolumeMapper";
import vtkOpenGLRenderWindow from "@kitware/vtk.js/Rendering/OpenGL/RenderWindow";
import { createVolume, voxelArray, type Volume } from "@volumevisual/volume";
import { volumeBox } from "../src/core/camera.ts";
import { fromQuat, multiply, translation } from "../src/core/mat4.ts";
import { referenceStep, stepLength } from "../src/core/sampling.ts";
import { hexToRgb } from "../src/core/transfer-table.ts";
import { createViewer } from "../src/gl/viewer.ts";
import { BENCH_ORIGIN, type BenchApi, type BenchGlobal, type BenchVolume } from "./protocol.ts";

let cached: { url: string; volume: Volume } | null = null;
async function load(meta: BenchVolume): Promise<Volume> {
  if (cached?.url === meta.url) return cached.volume;
  const bytes = await (await fetch(BENCH_ORIGIN + meta.url)).arrayBuffer();
  const volume = createVolume({
    dims: meta.dims,
    spacing: meta.spacing,
    type: meta.type,
    range: meta.range,
    data: voxelArray(meta.type, bytes),
  });
  cached = { url: meta.url, volume };
  return volume;
}

/** The whole image, base64 RGBA rows from the bottom (both sides alike), for the quality comparison. */
function readAll(gl: WebGL2RenderingContext, size: number): string {
  const pixels = new Uint8Array(size * size * 4);
  gl.readPixels(0, 0, size, size, gl.RGBA, gl.UNSIGNED_BYTE, pixels);
  let s = "";
  for (let i = 0; i < pixels.length; i += 0x8000) s += String.fromCharCode(...pixels.subarray(i, i + 0x8000));
  return btoa(s);
}

function time(frames: number, draw: () => void, finish: () => void): number[] {
  draw();
  finish(); // warm-up: compile shaders, upload textures
  const out: number[] = [];
  for (let i = 0; i < frames; i++) {
    const t0 = performance.now();
    draw();
    finish();
    out.push(performance.now() - t0);
  }
  return out;
}

const api: BenchApi = {
  async ours(meta, c) {
    const volume = await load(meta);
    const canvas = document.createElement("canvas");
    canvas.style.width = canvas.style.height = `${c.size}px`;
    document.body.append(canvas);
    const viewer = createViewer(canvas, { pixelRatio: 1 });
    viewer.addPanel({ x: 0, y: 0, width: c.size, height: c.size }, "dvr");
    viewer.setVolume(volume);
    viewer.setParams(c.params);
    const gl = canvas.getContext("webgl2")!;
    const pixel = new Uint8Array(4);
    const frames = time(
      c.frames,
      () => viewer.render(),
      () => gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel),
    );
    viewer.render();
    const rgba = readAll(gl, c.size);
    viewer.dispose();
    gl.getExtension("WEBGL_lose_context")?.loseContext();
    canvas.remove();
    return { frames, rgba };
  },

  async vtk(meta, c) {
    const volume = await load(meta);
    const { params } = c;
    const container = document.createElement("div");
    container.id = "vtk";
    document.body.append(container);
    const renderWindow = vtkRenderWindow.newInstance();
    const renderer = vtkRenderer.newInstance({ background: hexToRgb(params.background) });
    renderWindow.addRenderer(renderer);
    const glWindow = vtkOpenGLRenderWindow.newInstance();
    renderWindow.addView(glWindow);
    glWindow.setContainer(container);
    glWindow.setSize(c.size, c.size);
    // vtk.js's volume pass asks the interactor whether it is animating.
    const interactor = vtkRenderWindowInteractor.newInstance();
    interactor.setView(glWindow);
    interactor.initialize();

    const image = vtkImageData.newInstance({ spacing: [...volume.spacing], origin: [0, 0, 0] });
    image.setDimensions([...volume.dims]);
    image.getPointData().setScalars(vtkDataArray.newInstance({ numberOfComponents: 1, values: volume.data }));
    const [min, max] = volume.range;
    const toData = (v: number) => min + v * (max - min);
    const ctf = vtkColorTransferFunction.newInstance();
    for (const n of params.transferFunction.colorNodes) ctf.addRGBPoint(toData(n.value), ...hexToRgb(n.color));
    const pwf = vtkPiecewiseFunction.newInstance();
    for (const n of params.transferFunction.opacityNodes) pwf.addPoint(toData(n.value), n.opacity);

    // The same distances in physical units: our reference step is half the finest voxel, opacity is per reference
    // step (vtk.js's scalar opacity unit distance), and the sample distance is the reference step over the rate.
    const box = volumeBox(volume.dims, volume.spacing);
    const perObject = 1 / box.objectPerPhysical;
    const mapper = vtkVolumeMapper.newInstance();
    mapper.setInputData(image);
    mapper.setAutoAdjustSampleDistances(false);
    mapper.setSampleDistance(stepLength(box, params.samplingRate) * perObject);
    mapper.setMaximumSamplesPerRay(100_000);
    const actor = vtkVolume.newInstance();
    actor.setMapper(mapper);
    const property = actor.getProperty();
    property.setRGBTransferFunction(0, ctf);
    property.setScalarOpacity(0, pwf);
    property.setScalarOpacityUnitDistance(0, referenceStep(box) * perObject);
    property.setInterpolationTypeToLinear();
    property.setShade(params.lighting.enabled);
    property.setAmbient(params.lighting.ambient);
    property.setDiffuse(params.lighting.diffuse);
    property.setSpecular(params.lighting.specular);
    property.setSpecularPower(params.lighting.shininess);
    // Our view exactly: the rotation about the volume's center, the camera 2 bounding-sphere radii away with a
    // 60 degree field of view (core/camera.ts), in vtk.js's physical units.
    const center = box.extent.map((e) => e / 2) as [number, number, number];
    const [cx, cy, cz] = center;
    actor.setUserMatrix(
      Float32Array.from(
        multiply(translation(cx, cy, cz), multiply(fromQuat(params.view.rotation), translation(-cx, -cy, -cz))),
      ),
    );
    renderer.addVolume(actor);
    const camera = renderer.getActiveCamera();
    camera.setViewAngle(60);
    camera.setFocalPoint(cx, cy, cz);
    camera.setPosition(cx, cy, cz + 2 / box.objectPerPhysical);
    camera.setViewUp(0, 1, 0);
    renderer.resetCameraClippingRange();

    const gl = (glWindow.getCanvas() as HTMLCanvasElement).getContext("webgl2")!;
    const pixel = new Uint8Array(4);
    const frames = time(
      c.frames,
      () => renderWindow.render(),
      () => gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel),
    );
    renderWindow.render();
    const rgba = readAll(gl, c.size);
    interactor.delete();
    renderWindow.delete();
    glWindow.delete();
    gl.getExtension("WEBGL_lose_context")?.loseContext();
    container.remove();
    return { frames, rgba };
  },
};

(globalThis as unknown as BenchGlobal).volumeVisualBench = api;
document.title = "ready";
