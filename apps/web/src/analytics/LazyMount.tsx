// Renders its children once they come near the viewport: a class of 500 students has thousands of marks in its
// parameter plots, and drawing all of them before the first screen shows would freeze the page. Where the browser
// has no IntersectionObserver, children render at once.
import { type ReactNode, useEffect, useRef, useState } from "react";

export function LazyMount({ children, minHeight = 160 }: { children: ReactNode; minHeight?: number }) {
  const ref = useRef<HTMLDivElement | null>(null);
  const [shown, setShown] = useState(() => typeof IntersectionObserver === "undefined");
  useEffect(() => {
    const el = ref.current;
    if (shown || !el) return;
    const observer = new IntersectionObserver(
      (entries) => {
        if (entries.some((e) => e.isIntersecting)) {
          setShown(true);
          observer.disconnect();
        }
      },
      { rootMargin: "400px 0px" },
    );
    observer.observe(el);
    return () => observer.disconnect();
  }, [shown]);
  return (
    <div ref={ref} style={shown ? undefined : { minHeight }}>
      {shown ? children : <p className="vv-muted">Drawing when scrolled into view…</p>}
    </div>
  );
}
