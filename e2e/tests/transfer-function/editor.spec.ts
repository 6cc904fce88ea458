// The transfer function editor and the color picker in Chromium, mounted by apps/web/harness exactly as the study
// component wires them: pointer, keyboard and touch editing, undo steps per gesture,
// data units on screen, the isovalue marker, the picker applying to the selection, and crisp resizing canvases.
import type { Locator, Page } from "@playwright/test";
import { expect, test } from "../../fixtures.ts";
import { buildHarness, harnessState, openHarness, removeHarness } from "./harness.ts";

test.beforeAll(() => buildHarness());
test.afterAll(() => removeHarness());

async function center(locator: Locator): Promise<{ x: number; y: number }> {
  const box = await locator.boundingBox();
  if (!box) throw new Error("not visible");
  return { x: box.x + box.width / 2, y: box.y + box.height / 2 };
}

const point = (page: Page, n: number, of: number) => page.getByRole("slider", { name: `Opacity point ${n} of ${of}` });
const stop = (page: Page, n: number, of: number) => page.getByRole("slider", { name: `Color stop ${n} of ${of}` });

test.describe("on a high-DPI screen", () => {
  test.use({ deviceScaleFactor: 2 });

  test("shows the function in data units, marks the isovalue, and stays crisp as it resizes", async ({ page }) => {
    await openHarness(page);
    await expect(point(page, 2, 3)).toHaveAttribute("aria-valuetext", "value -200 HU, opacity 0");
    await expect(stop(page, 3, 3)).toHaveAttribute("aria-valuetext", "value 3000 HU, color #b40426");
    await expect(page.locator(".vv-tf__axis .tick text").first()).toHaveText("−1,000");
    await expect(page.locator(".vv-tf__axis .tick text").last()).toHaveText("3,000");

    // The isosurface's color is the transfer function's color at the normalized isovalue.
    const iso = page.getByRole("img", { name: /^Isovalue 400 HU, isosurface color #[0-9a-f]{6}$/ });
    await expect(iso).toBeVisible();
    await page.getByRole("slider", { name: "Isovalue", exact: true }).fill("3000");
    await expect(page.getByRole("img", { name: "Isovalue 3000 HU, isosurface color #b40426" })).toBeVisible();

    const canvases = page.locator(".vv-tf__plot canvas");
    const backing = () =>
      canvases.evaluateAll((els) =>
        (els as HTMLCanvasElement[]).map((c) => [c.width, Math.round(c.getBoundingClientRect().width * 2)]),
      );
    for (const [device, css] of await backing()) expect(device).toBe(css);
    const wide = (await backing())[0]![0];
    await page.getByLabel("Panel width").fill("420");
    await expect.poll(async () => (await backing())[0]![0]).toBeLessThan(wide!);
    for (const [device, css] of await backing()) expect(device).toBe(css);

    // The log scale redraws the histogram (the air peak dwarfs everything on a linear scale).
    const histogram = () => canvases.first().evaluate((c) => (c as HTMLCanvasElement).toDataURL());
    const logged = await histogram();
    await page.getByRole("checkbox", { name: "Log scale" }).uncheck();
    await expect.poll(histogram).not.toBe(logged);
  });
});

test("pointer: a press adds a point, a drag moves it, each gesture is one undo step", async ({ page }) => {
  await openHarness(page);
  const svg = page.locator(".vv-tf__svg");
  const box = (await svg.boundingBox())!;
  await page.mouse.move(box.x + box.width * 0.6, box.y + 40);
  await page.mouse.down();
  await page.mouse.move(box.x + box.width * 0.7, box.y + 60, { steps: 12 });
  await page.mouse.up();
  let state = await harnessState(page);
  expect(state.tf.opacityNodes).toHaveLength(4);
  expect(state.undo).toBe(1);
  expect(state.selection).toEqual({ kind: "opacity", index: 2 });
  await expect(point(page, 3, 4)).toBeFocused();
  await expect(page.getByText("Opacity point 3 of 4")).toBeVisible();

  // Dragged past its right-hand neighbour and above the plot, a point stops at the neighbour and at opacity 1.
  const third = await center(point(page, 3, 4));
  await page.mouse.move(third.x, third.y);
  await page.mouse.down();
  await page.mouse.move(box.x + box.width + 80, box.y - 40, { steps: 8 });
  await page.mouse.up();
  state = await harnessState(page);
  expect(state.tf.opacityNodes[2]!.value).toBe(1);
  expect(state.tf.opacityNodes[2]!.opacity).toBe(1);
  expect(state.undo).toBe(2);

  await page.getByRole("button", { name: "Undo" }).click();
  await page.getByRole("button", { name: "Undo" }).click();
  state = await harnessState(page);
  expect(state.tf.opacityNodes).toHaveLength(3);
  expect(state.redo).toBe(2);
  await point(page, 1, 3).focus();
  await page.keyboard.press("Control+Shift+Z");
  expect((await harnessState(page)).tf.opacityNodes).toHaveLength(4);

  // Double-click removes a point; double-clicking empty space adds nothing and leaves no undo step.
  const before = await harnessState(page);
  const target = await center(point(page, 3, 4));
  await page.mouse.dblclick(target.x, target.y);
  state = await harnessState(page);
  expect(state.tf.opacityNodes).toHaveLength(3);
  expect(state.undo).toBe(before.undo + 1);
  await page.mouse.dblclick(box.x + box.width * 0.4, box.y + 30);
  expect(await harnessState(page)).toMatchObject({ tf: state.tf, undo: state.undo });
});

test("keyboard: arrows nudge, Shift takes bigger steps, a burst is one undo step, Delete removes", async ({ page }) => {
  // The page's clock is stopped while keys are pressed, so "a burst" does not depend on how busy the machine is.
  await page.clock.install();
  await openHarness(page);
  await page.clock.pauseAt(Date.now() + 1000);
  const second = point(page, 2, 3);
  await second.focus();
  expect((await harnessState(page)).selection).toEqual({ kind: "opacity", index: 1 });
  for (let i = 0; i < 3; i++) await page.keyboard.press("ArrowUp");
  await page.keyboard.press("Shift+ArrowRight");
  await expect(second).toHaveAttribute("aria-valuetext", "value 200 HU, opacity 0.03");
  expect((await harnessState(page)).undo).toBe(1);
  // A second later the next press is a new step.
  await page.clock.fastForward(1500);
  await page.keyboard.press("End");
  await expect(second).toHaveAttribute("aria-valuetext", "value 200 HU, opacity 1");
  expect((await harnessState(page)).undo).toBe(2);
  await page.keyboard.press("Control+z");
  await expect(second).toHaveAttribute("aria-valuetext", "value 200 HU, opacity 0.03");
  await page.keyboard.press("Control+z");
  await expect(second).toHaveAttribute("aria-valuetext", "value -200 HU, opacity 0");

  // Exact entry in data units.
  const valueField = page.getByRole("textbox", { name: "Value (HU)" });
  await valueField.fill("500");
  await valueField.press("Enter");
  await expect(second).toHaveAttribute("aria-valuetext", "value 500 HU, opacity 0");
  await page.getByRole("textbox", { name: "Opacity" }).fill("0.35");
  await page.getByRole("textbox", { name: "Opacity" }).press("Enter");
  await expect(second).toHaveAttribute("aria-valuetext", "value 500 HU, opacity 0.35");

  await second.focus();
  await page.keyboard.press("Delete");
  await expect(point(page, 1, 2)).toBeFocused();
  await expect(page.locator(".vv-tf").getByRole("status")).toHaveText("Opacity point removed");
  expect((await harnessState(page)).tf.opacityNodes.map((n) => n.value)).toEqual([0, 1]);
  await page.keyboard.press("Backspace");
  await page.keyboard.press("Backspace");
  // The last point stays.
  await expect(page.getByRole("slider", { name: /^Opacity point/ })).toHaveCount(1);
  await expect(page.getByRole("button", { name: "Add point" })).toBeEnabled();
  await page.getByRole("button", { name: "Add point" }).click();
  await expect(page.getByRole("slider", { name: /^Opacity point/ })).toHaveCount(2);
});

test("color stops and the picker: the picker colors the selected point, one undo step per drag", async ({ page }) => {
  await openHarness(page);
  const svg = (await page.locator(".vv-tf__svg").boundingBox())!;
  const barY = (await center(stop(page, 1, 3))).y;
  await page.mouse.click(svg.x + svg.width * 0.3, barY);
  await expect(stop(page, 2, 4)).toBeFocused();
  await expect(page.getByRole("heading", { name: "Color of color stop 2" })).toBeVisible();

  const hex = page.getByRole("textbox", { name: "Hex" });
  await hex.fill("#00FF00");
  await hex.press("Enter");
  expect((await harnessState(page)).tf.colorNodes[1]!.color).toBe("#00ff00");
  await hex.fill("zz");
  await hex.press("Enter");
  await expect(page.getByRole("alert")).toHaveText("Use a color like #1e90ff");
  expect((await harnessState(page)).tf.colorNodes[1]!.color).toBe("#00ff00");
  await hex.press("Escape");

  await page.getByRole("button", { name: "Pure red #ff0000" }).click();
  expect((await harnessState(page)).tf.colorNodes[1]!.color).toBe("#ff0000");
  await expect(page.getByRole("group", { name: "Recent" }).getByRole("button")).toHaveCount(2);

  // One drag across the saturation and brightness area is one undo step.
  const undoBefore = (await harnessState(page)).undo;
  const area = (await page.getByRole("slider", { name: "Saturation and brightness" }).boundingBox())!;
  await page.mouse.move(area.x + 10, area.y + 10);
  await page.mouse.down();
  await page.mouse.move(area.x + area.width - 10, area.y + area.height / 2, { steps: 15 });
  await page.mouse.up();
  let state = await harnessState(page);
  expect(state.undo).toBe(undoBefore + 1);
  expect(state.tf.colorNodes[1]!.color).not.toBe("#ff0000");
  await page.getByRole("button", { name: "Undo" }).click();
  expect((await harnessState(page)).tf.colorNodes[1]!.color).toBe("#ff0000");

  // Hue by keyboard: red, 20 degrees on, is orange-red.
  const hue = page.getByRole("slider", { name: "Hue" });
  await hue.focus();
  await page.keyboard.press("Shift+ArrowRight");
  await page.keyboard.press("Shift+ArrowRight");
  await expect(hue).toHaveAttribute("aria-valuetext", "hue 20 degrees");
  expect((await harnessState(page)).tf.colorNodes[1]!.color).toBe("#ff5500");

  // A selected opacity point is colored through a color stop at its value (here the one already at 3000 HU).
  await point(page, 3, 3).focus();
  await expect(page.getByRole("heading", { name: "Color of opacity point 3" })).toBeVisible();
  await page.getByRole("button", { name: "Black #000000" }).click();
  state = await harnessState(page);
  expect(state.tf.colorNodes).toHaveLength(4);
  expect(state.tf.colorNodes[3]).toEqual({ value: 1, color: "#000000" });

  // The swatches are one tab stop, walked with the arrow keys.
  await page.getByRole("button", { name: "White #ffffff" }).focus();
  await page.keyboard.press("ArrowRight");
  await expect(page.getByRole("button", { name: "Light gray #d9d9d9" })).toBeFocused();
  await page.keyboard.press("ArrowDown");
  await expect(page.getByRole("button", { name: "Orange #f28e2b" })).toBeFocused();
});

test.describe("on a touch screen", () => {
  test.use({ hasTouch: true });

  test("a tap adds a point and a finger drags it", async ({ page }) => {
    await openHarness(page);
    const svg = (await page.locator(".vv-tf__svg").boundingBox())!;
    await page.touchscreen.tap(svg.x + svg.width * 0.5, svg.y + 50);
    expect((await harnessState(page)).tf.opacityNodes).toHaveLength(4);

    // A finger lands a little off the point (the touch grab radius is generous) and drags it down.
    const { x, y } = await center(point(page, 3, 4));
    const cdp = await page.context().newCDPSession(page);
    const touch = async (type: "touchStart" | "touchMove" | "touchEnd", px: number, py: number) =>
      cdp.send("Input.dispatchTouchEvent", { type, touchPoints: type === "touchEnd" ? [] : [{ x: px, y: py }] });
    await touch("touchStart", x + 12, y + 8);
    for (let i = 1; i <= 6; i++) await touch("touchMove", x + 12, y + 8 + i * 10);
    await touch("touchEnd", x + 12, y + 68);
    const state = await harnessState(page);
    expect(state.tf.opacityNodes[2]!.opacity).toBeLessThan(0.4);
    expect(state.undo).toBe(2);
  });
});
