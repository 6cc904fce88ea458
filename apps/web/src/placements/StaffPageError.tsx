// What a staff page (quiz settings, regrade requests) shows when its data cannot be loaded: the server's message,
// and for a missing or student session, the way in: a launch from the LMS or the sign-in page.
export function StaffPageError(props: {
  title: string;
  message: string;
  httpStatus: number | null;
  className?: string;
  onRetry?: () => void;
}) {
  return (
    <main id="main" className={props.className ?? "vv-page vv-admin"}>
      <h1>{props.title}</h1>
      <p role="alert">{props.message}</p>
      {props.httpStatus === 401 && (
        <p>
          Open the quiz from your course in the LMS, or <a href="/sign-in">sign in</a> as an instructor or TA.
        </p>
      )}
      {props.httpStatus === 403 && <p>This page is for the course&apos;s instructors and teaching assistants.</p>}
      {props.onRetry && (
        <button type="button" className="vv-button" onClick={props.onRetry}>
          Try again
        </button>
      )}
    </main>
  );
}
