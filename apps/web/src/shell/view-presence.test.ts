import { describe, expect, it } from "vitest";
import { countThreeDView, subscribeThreeDViews, threeDViewCount } from "./view-presence.ts";

describe("3D view presence", () => {
  it("counts views in and out, once each, and tells listeners", () => {
    const seen: number[] = [];
    const stop = subscribeThreeDViews(() => seen.push(threeDViewCount()));
    expect(threeDViewCount()).toBe(0);
    const outA = countThreeDView();
    const outB = countThreeDView();
    expect(threeDViewCount()).toBe(2);
    outA();
    outA(); // React may run a cleanup twice in development; the count must not go below the views on the page.
    expect(threeDViewCount()).toBe(1);
    outB();
    expect(threeDViewCount()).toBe(0);
    expect(seen).toEqual([1, 2, 1, 0]);
    stop();
    countThreeDView()();
    expect(seen).toEqual([1, 2, 1, 0]);
  });
});
