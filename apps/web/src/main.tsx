import { StrictMode } from "react";
import { createRoot } from "react-dom/client";
import { App } from "./App.tsx";
import { takeLaunchSession } from "./pages/lti/launch-session.ts";
import { startStudyEarly } from "./study/early-start.ts";

// An LTI launch in a cookie-less frame hands its session over in the URL fragment; take it before anything fetches.
takeLaunchSession();
// After the launch's session is in place (its fetches carry it): /study/<id> starts its code and data now.
startStudyEarly(window.location);

const root = document.getElementById("root");
if (!root) throw new Error("index.html has no #root element");
createRoot(root).render(
  <StrictMode>
    <App />
  </StrictMode>,
);
