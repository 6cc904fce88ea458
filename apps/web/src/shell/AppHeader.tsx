// The header bar on every page: logo and name (home), the main links, the view hints on the study pages, and who
// is signed in (SessionControls).
import { Link } from "../router/router.tsx";
import { authoringPath } from "../router/routes.ts";
import { useSession } from "../lib/session/session.ts";
import { InputHints } from "./InputHints.tsx";
import { Logo } from "./Logo.tsx";
import { SessionControls } from "./SessionControls.tsx";

export interface AppHeaderProps {
  /** The current page's route name, to mark its link. */
  current: string;
  /** Show how to rotate, pan and zoom (the study component and the quiz player). */
  hints?: boolean;
}

export function AppHeader({ current, hints = false }: AppHeaderProps) {
  const session = useSession();
  const here = (name: string) => (current === name ? ("page" as const) : undefined);
  const instructor = session.status === "ready" && session.session?.role === "instructor";
  return (
    <header className="vv-header">
      <Link href="/" className="vv-brand" aria-label="VolumeVisual home">
        <Logo />
        <span className="vv-brand__name">VolumeVisual</span>
      </Link>
      <nav className="vv-nav" aria-label="Main">
        <Link href="/study" aria-current={here("study")}>
          Study
        </Link>
        <Link href="/about" aria-current={here("about")}>
          About
        </Link>
        {instructor && (
          <Link href={authoringPath()} aria-current={current.startsWith("authoring") ? "page" : undefined}>
            Author quizzes
          </Link>
        )}
      </nav>
      {hints && <InputHints />}
      <SessionControls />
    </header>
  );
}
