// The onboarding tour as a dialog that points at each part in turn (tour-steps.ts): Next and Back, Skip tour,
// Escape to leave, arrow keys to move; it is remembered once finished or skipped, and Help starts it again.
import { useEffect, useId, useLayoutEffect, useRef, useState } from "react";
import { rememberTour } from "../persist.ts";
import { useStudy } from "../store/context.tsx";
import { TOUR_STEPS } from "./tour-steps.ts";
import "./tour.css";

interface Box {
  top: number;
  left: number;
  width: number;
  height: number;
}

const PAD = 6;
const CARD_WIDTH = 340;

function cardPosition(target: Box | null): { top: number; left: number } {
  const vw = window.innerWidth;
  const vh = window.innerHeight;
  const width = Math.min(CARD_WIDTH, vw - 24);
  if (!target) return { top: Math.max(24, vh / 2 - 120), left: (vw - width) / 2 };
  const below = target.top + target.height + PAD + 12;
  const top = below + 200 < vh ? below : Math.max(12, target.top - 220);
  const left = Math.min(Math.max(12, target.left), vw - width - 12);
  return { top: Math.min(top, vh - 200), left };
}

export function Tour() {
  const step = useStudy((s) => s.tourStep);
  const setStep = useStudy((s) => s.setTourStep);
  const setGroupOpen = useStudy((s) => s.setGroupOpen);
  const titleId = useId();
  const cardRef = useRef<HTMLDivElement>(null);
  const [box, setBox] = useState<Box | null>(null);
  const current = step === null ? null : (TOUR_STEPS[step] ?? null);

  useLayoutEffect(() => {
    if (!current) return;
    if (current.group) setGroupOpen(current.group, true);
    const measure = () => {
      const el = current.target ? document.querySelector<HTMLElement>(`[data-tour="${current.target}"]`) : null;
      if (!el) {
        setBox(null);
        return;
      }
      const r = el.getBoundingClientRect();
      setBox({ top: r.top, left: r.left, width: r.width, height: r.height });
    };
    const el = current.target ? document.querySelector<HTMLElement>(`[data-tour="${current.target}"]`) : null;
    el?.scrollIntoView({ block: "nearest", inline: "nearest" });
    measure();
    const frame = requestAnimationFrame(measure);
    window.addEventListener("resize", measure);
    window.addEventListener("scroll", measure, true);
    return () => {
      cancelAnimationFrame(frame);
      window.removeEventListener("resize", measure);
      window.removeEventListener("scroll", measure, true);
    };
  }, [current, setGroupOpen]);

  useEffect(() => {
    if (current) cardRef.current?.focus();
  }, [current]);

  if (step === null || !current) return null;
  const last = step === TOUR_STEPS.length - 1;
  const finish = (record: "done" | "skipped") => {
    rememberTour(record);
    setStep(null);
  };
  const go = (to: number) => {
    if (to < 0) return;
    if (to >= TOUR_STEPS.length) finish("done");
    else setStep(to);
  };
  const pos = cardPosition(box);

  return (
    <div className="vv-tour" data-testid="tour">
      <div className="vv-tour__backdrop" data-dim={!box || undefined} onClick={() => finish("skipped")} />
      {box && (
        <div
          className="vv-tour__spotlight"
          aria-hidden="true"
          style={{
            top: box.top - PAD,
            left: box.left - PAD,
            width: box.width + 2 * PAD,
            height: box.height + 2 * PAD,
          }}
        />
      )}
      <div
        ref={cardRef}
        className="vv-tour__card"
        role="dialog"
        aria-modal="true"
        aria-labelledby={titleId}
        tabIndex={-1}
        style={{ top: pos.top, left: pos.left }}
        onKeyDown={(e) => {
          if (e.key === "Escape") finish("skipped");
          else if (e.key === "ArrowRight") go(step + 1);
          else if (e.key === "ArrowLeft") go(step - 1);
          else return;
          e.preventDefault();
        }}
      >
        <p className="vv-tour__count">
          Step {step + 1} of {TOUR_STEPS.length}
        </p>
        <h2 id={titleId} className="vv-tour__title">
          {current.title}
        </h2>
        <p className="vv-tour__body">{current.body}</p>
        <div className="vv-tour__actions">
          <button type="button" className="vv-button vv-button--ghost" onClick={() => finish("skipped")}>
            Skip tour
          </button>
          <span className="vv-tour__nav">
            <button type="button" className="vv-button" disabled={step === 0} onClick={() => go(step - 1)}>
              Back
            </button>
            <button type="button" className="vv-button vv-button--primary" onClick={() => go(step + 1)}>
              {last ? "Done" : "Next"}
            </button>
          </span>
        </div>
      </div>
    </div>
  );
}
