// Polite announcements for screen readers: what an action did, said once, without moving focus.
import { type CSSProperties, useCallback, useState } from "react";

const visuallyHidden: CSSProperties = {
  position: "absolute",
  width: 1,
  height: 1,
  margin: -1,
  padding: 0,
  overflow: "hidden",
  clip: "rect(0 0 0 0)",
  whiteSpace: "nowrap",
  border: 0,
};

export function useAnnouncer(): { message: string; announce: (text: string) => void } {
  const [message, setMessage] = useState("");
  // The same text twice in a row would not be read again; a trailing no-break space makes it new.
  const announce = useCallback((text: string) => setMessage((prev) => (prev === text ? `${text}\u00a0` : text)), []);
  return { message, announce };
}

export function LiveRegion({ message }: { message: string }) {
  return (
    <div role="status" aria-live="polite" aria-atomic="true" style={visuallyHidden}>
      {message}
    </div>
  );
}
