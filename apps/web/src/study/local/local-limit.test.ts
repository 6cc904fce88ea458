import { describe, expect, it, vi } from "vitest";
import type { LocalVolumes } from "./local-deps.ts";
import { describeLimit, downsampledDims, LOCAL_LIMIT_SETTING, localVolumeLimit } from "./local-limit.ts";
import { LOCAL_VOLUME_MAX_BYTES } from "./local-process.ts";
import type { LocalRequest, LocalResponse } from "./local-protocol.ts";
import { createLocalPanelStore } from "./local-store.ts";

const storage = (value: string | null) => ({ getItem: (key: string) => (key === LOCAL_LIMIT_SETTING ? value : null) });

describe("the memory limit in force", () => {
  it("is the default unless the setting lowers it to a whole number of bytes; it never rises", () => {
    expect(localVolumeLimit(null)).toBe(LOCAL_VOLUME_MAX_BYTES);
    expect(localVolumeLimit(storage(null))).toBe(LOCAL_VOLUME_MAX_BYTES);
    expect(localVolumeLimit(storage("65536"))).toBe(65536);
    expect(localVolumeLimit(storage(" 1 "))).toBe(1);
    for (const ignored of ["", "0", "-5", "1.5", "64k", String(LOCAL_VOLUME_MAX_BYTES), String(2 ** 40)])
      expect(localVolumeLimit(storage(ignored)), ignored).toBe(LOCAL_VOLUME_MAX_BYTES);
    const refusing = {
      getItem: () => {
        throw new DOMException("denied", "SecurityError");
      },
    };
    expect(localVolumeLimit(refusing)).toBe(LOCAL_VOLUME_MAX_BYTES);
  });

  it("is stated as 512³ at 16 bits, or as lowered by the setting", () => {
    expect(describeLimit(LOCAL_VOLUME_MAX_BYTES)).toBe("256.0 MiB of voxels (512³ at 16 bits)");
    expect(describeLimit(65536)).toBe("64.0 KiB of voxels (lowered by this browser's vv.local.maxBytes setting)");
  });

  it("names the grid the offer would open, halving as downsampleByTwo does", () => {
    expect(downsampledDims([129, 97, 81], 2)).toEqual([32, 24, 20]);
    expect(downsampledDims([1024, 3, 1], 3)).toEqual([128, 1, 1]);
    expect(downsampledDims([7, 7, 7], 0)).toEqual([7, 7, 7]);
  });
});

/** A worker that answers every "open" without a downsample with the offer, and records the requests. */
function offeringWorker(requests: LocalRequest[]): Worker {
  const worker = {
    onmessage: null as ((e: MessageEvent<LocalResponse>) => void) | null,
    onerror: null,
    terminate() {},
    postMessage(request: LocalRequest) {
      requests.push(request);
      if (request.type !== "open" || request.downsample) return;
      queueMicrotask(() =>
        worker.onmessage?.({
          data: {
            type: "needs-downsample",
            name: "big.nrrd",
            dims: [129, 97, 81],
            voxelType: "uint16",
            bytes: 129 * 97 * 81 * 2,
            halvings: 2,
          },
        } as unknown as MessageEvent<LocalResponse>),
      );
    },
  };
  return worker as unknown as Worker;
}

describe("the downsample offer in the panel store", () => {
  const file = new File([new Uint8Array(4)], "big.nrrd");

  it("sends the limit with every job, and accepting reruns it with the offered halvings", async () => {
    const requests: LocalRequest[] = [];
    const store = createLocalPanelStore({
      volumes: {} as LocalVolumes,
      onReady: () => undefined,
      createWorker: () => offeringWorker(requests),
      maxBytes: 65536,
    });
    expect(store.getState().maxBytes).toBe(65536);
    store.getState().open([file]);
    await vi.waitFor(() => expect(store.getState().question?.kind).toBe("downsample"));
    store.getState().downsample();
    expect(requests.map((r) => r.type === "open" && [r.maxBytes, r.downsample])).toEqual([
      [65536, undefined],
      [65536, 2],
    ]);
    expect(store.getState().question).toBeNull();
    expect(store.getState().job).not.toBeNull();
  });

  it("declining opens nothing and says why, with the sizes; Dismiss clears it", async () => {
    const requests: LocalRequest[] = [];
    const onReady = vi.fn();
    const store = createLocalPanelStore({
      volumes: {} as LocalVolumes,
      onReady,
      createWorker: () => offeringWorker(requests),
      maxBytes: 65536,
    });
    store.getState().open([file]);
    await vi.waitFor(() => expect(store.getState().question?.kind).toBe("downsample"));
    store.getState().decline();
    const s = store.getState();
    expect([s.question, s.files, s.job, s.error]).toEqual([null, null, null, null]);
    expect(s.notice).toBe(
      "big.nrrd was not opened: its 129×97×81 uint16 voxels take 1.9 MiB, more than this browser can safely hold " +
        "(up to 64.0 KiB of voxels (lowered by this browser's vv.local.maxBytes setting)). The data set on screen " +
        'stays. To open it, pick it again and choose "Downsample and open".',
    );
    expect(requests.length).toBe(1);
    expect(onReady).not.toHaveBeenCalled();
    store.getState().dismiss();
    expect(store.getState().notice).toBeNull();
  });
});
