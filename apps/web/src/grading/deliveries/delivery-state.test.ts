import { describe, expect, it } from "vitest";
import { deliveryState } from "./delivery-state.ts";

const at = "2026-12-16T00:00:00.000Z";
const tr = (outcome: "sent" | "unchanged" | "superseded" | "failed") => ({
  outcome,
  at,
  httpStatus: null,
  message: "",
});

describe("deliveryState", () => {
  it("names each server state", () => {
    expect(deliveryState({ state: "no_lms", history: [] })).toBe("not_sent");
    expect(deliveryState({ state: "waiting", history: [] })).toBe("pending");
    expect(deliveryState({ state: "retrying", history: [tr("failed")] })).toBe("failed");
    expect(deliveryState({ state: "delivered", history: [tr("sent"), tr("failed")] })).toBe("delivered");
  });
  it("tells an unchanged grade by its newest try", () => {
    expect(deliveryState({ state: "delivered", history: [tr("unchanged"), tr("sent")] })).toBe("unchanged");
    expect(deliveryState({ state: "delivered", history: [tr("sent"), tr("unchanged")] })).toBe("delivered");
  });
});
