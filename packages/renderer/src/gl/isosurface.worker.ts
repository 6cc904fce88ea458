// Marching cubes off the main thread, for an isovalue without a prebuilt mesh. Holds one volume;
// answers extract requests with transferable mesh buffers. Driven by isosurface-extractor.ts.
import { createVolume, marchingCubes, type Volume } from "@volumevisual/volume";
import type { IsosurfaceRequest, IsosurfaceResponse } from "./isosurface-extractor.ts";

let volume: Volume | null = null;

function reply(message: IsosurfaceResponse, transfer: Transferable[] = []): void {
  self.postMessage(message, { transfer });
}

self.onmessage = (event: MessageEvent<IsosurfaceRequest>) => {
  const request = event.data;
  if (request.type === "volume") {
    volume = createVolume(request.volume);
    return;
  }
  if (!volume) {
    reply({ type: "error", id: request.id, message: "no volume" });
    return;
  }
  try {
    const started = performance.now();
    const mesh = marchingCubes(volume, request.isovalue);
    const positions = mesh.positions;
    const normals = mesh.normals;
    const indices = mesh.indices;
    reply({ type: "mesh", id: request.id, positions, normals, indices, ms: performance.now() - started }, [
      positions.buffer,
      normals.buffer,
      indices.buffer,
    ]);
  } catch (err) {
    reply({ type: "error", id: request.id, message: err instanceof Error ? err.message : String(err) });
  }
};
