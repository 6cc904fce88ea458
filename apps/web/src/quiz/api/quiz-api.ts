// The quiz player's and the settings page's calls to the API (apps/api routes/placements.ts, attempts.ts,
// grading.ts, quiz-images.ts). Every reply is parsed with the shared schemas once, here; errors become HttpError with the
// server's code and message ({ "error": { "code", "message" } }).
import {
  AccommodationListSchema,
  AccommodationSchema,
  AttemptSummarySchema,
  AttemptViewSchema,
  GradingStatusSchema,
  PlacementSchema,
  QuestionScoreSchema,
  QuizSchema,
  RegradeListSchema,
  NewRegradeSchema,
  RegradeSchema,
  ReleaseResultSchema,
  RetryResultSchema,
  SavedAnswerSchema,
  ScoreHistorySchema,
  SessionInfoSchema,
  StaffAttemptListSchema,
  StaffAttemptViewSchema,
  type AccommodationInput,
  type AttemptView,
  type PlacementOverrides,
  type SaveAnswerRequest,
  type ScoreInput,
} from "@volumevisual/quiz-schema";
import { z } from "zod";
import { errorOf, HttpError } from "../../lib/http/http-error.ts";
import { callJsonWithStatus } from "../../lib/http/call-json.ts";

/** Only what the settings page reads of /api/roster (apps/api routes/lti-api.ts). */
const RosterStudentsSchema = z.object({
  members: z.array(
    z.object({ userId: z.string().nullable(), displayName: z.string(), role: z.string(), status: z.string() }),
  ),
});

export { HttpError };

const enc = encodeURIComponent;

export interface StartedAttempt {
  view: AttemptView;
  /** true when this call started it (201), false when it resumed the one running (200). */
  created: boolean;
  /** The client's clock when the reply arrived, for the timer's clock offset. */
  receivedAt: number;
  sentAt: number;
}

export async function startAttempt(placementId: string): Promise<StartedAttempt> {
  const sentAt = Date.now();
  const { status, body } = await callJsonWithStatus(
    AttemptViewSchema,
    "POST",
    `/api/placements/${enc(placementId)}/attempts`,
  );
  return { view: body, created: status === 201, sentAt, receivedAt: Date.now() };
}

export async function fetchAttempt(attemptId: string, signal?: AbortSignal): Promise<StartedAttempt> {
  const sentAt = Date.now();
  const { body } = await callJsonWithStatus(
    AttemptViewSchema,
    "GET",
    `/api/attempts/${enc(attemptId)}`,
    undefined,
    signal,
  );
  return { view: body, created: false, sentAt, receivedAt: Date.now() };
}

export const submitAttempt = async (attemptId: string) =>
  (await callJsonWithStatus(AttemptSummarySchema, "POST", `/api/attempts/${enc(attemptId)}/submit`)).body;

export const fetchPlacement = async (placementId: string, signal?: AbortSignal) =>
  (await callJsonWithStatus(PlacementSchema, "GET", `/api/placements/${enc(placementId)}`, undefined, signal)).body;

/** What one save came to; the saver (save/answer-saver.ts) decides what to do about each. */
export type PutOutcome =
  | { kind: "saved"; version: number; savedAt: string }
  | { kind: "stale"; code: string; message: string }
  | { kind: "closed"; message: string }
  | { kind: "offline" }
  | { kind: "retry"; status: number; message: string }
  | { kind: "rejected"; status: number; code: string; message: string };

/**
 * PUT one answer. `keepalive` lets the request outlive the page (pagehide, a closed tab): the browser sends it even
 * as the document goes away (Fetch standard, "keepalive"; at most 64 KiB in flight, far above an answer's size).
 */
export async function putAnswer(
  attemptId: string,
  questionId: string,
  request: SaveAnswerRequest,
  options: { keepalive?: boolean } = {},
): Promise<PutOutcome> {
  let res: Response;
  try {
    res = await fetch(`/api/attempts/${enc(attemptId)}/answers/${enc(questionId)}`, {
      method: "PUT",
      credentials: "same-origin",
      headers: { "content-type": "application/json" },
      body: JSON.stringify(request),
      keepalive: options.keepalive ?? false,
    });
  } catch {
    return { kind: "offline" };
  }
  if (res.ok) {
    try {
      const saved = SavedAnswerSchema.parse(await res.json());
      return { kind: "saved", version: saved.version, savedAt: saved.savedAt };
    } catch {
      return { kind: "retry", status: res.status, message: "The server's reply could not be read." };
    }
  }
  const err = await errorOf(res);
  if (res.status === 409 && err.code === "attempt_closed") return { kind: "closed", message: err.message };
  if (res.status === 409) return { kind: "stale", code: err.code, message: err.message };
  if (res.status >= 500 || res.status === 408 || res.status === 429)
    return { kind: "retry", status: res.status, message: err.message };
  return { kind: "rejected", status: res.status, code: err.code, message: err.message };
}

const attemptBase = (attemptId: string, questionId: string) =>
  `/api/attempts/${enc(attemptId)}/questions/${enc(questionId)}`;

/** The server-rendered reference image of a parameter task (its parameters never reach the browser). */
export const referenceImageUrl = (attemptId: string, questionId: string, size = 512) =>
  `${attemptBase(attemptId, questionId)}/reference.png?size=${size}`;

export const figureImageUrl = (attemptId: string, questionId: string, figureId: string, size = 512) =>
  `${attemptBase(attemptId, questionId)}/figures/${enc(figureId)}.png?size=${size}`;

// Staff: settings, accommodations, attempts, scores, release.

export const putPlacementSettings = async (placementId: string, overrides: PlacementOverrides) =>
  (await callJsonWithStatus(PlacementSchema, "PUT", `/api/placements/${enc(placementId)}/settings`, overrides)).body;

export const fetchAccommodations = async (placementId: string) =>
  (await callJsonWithStatus(AccommodationListSchema, "GET", `/api/placements/${enc(placementId)}/accommodations`)).body
    .accommodations;

export const putAccommodation = async (placementId: string, userId: string, input: AccommodationInput) =>
  (
    await callJsonWithStatus(
      AccommodationSchema,
      "PUT",
      `/api/placements/${enc(placementId)}/accommodations/${enc(userId)}`,
      input,
    )
  ).body;

export async function deleteAccommodation(placementId: string, userId: string): Promise<void> {
  const res = await fetch(`/api/placements/${enc(placementId)}/accommodations/${enc(userId)}`, {
    method: "DELETE",
    credentials: "same-origin",
  });
  if (!res.ok) throw await errorOf(res);
}

export const fetchStaffAttempts = async (placementId: string) =>
  (await callJsonWithStatus(StaffAttemptListSchema, "GET", `/api/placements/${enc(placementId)}/attempts`)).body
    .attempts;

export const fetchAttemptReview = async (attemptId: string, signal?: AbortSignal) =>
  (await callJsonWithStatus(StaffAttemptViewSchema, "GET", `/api/attempts/${enc(attemptId)}/review`, undefined, signal))
    .body;

export const putScore = async (attemptId: string, questionId: string, input: ScoreInput) =>
  (
    await callJsonWithStatus(
      QuestionScoreSchema,
      "PUT",
      `/api/attempts/${enc(attemptId)}/scores/${enc(questionId)}`,
      input,
    )
  ).body;

export const releaseAttempt = async (attemptId: string) =>
  (await callJsonWithStatus(ReleaseResultSchema, "POST", `/api/attempts/${enc(attemptId)}/release`)).body;

export const releasePlacement = async (placementId: string, attemptIds?: string[]) =>
  (
    await callJsonWithStatus(
      ReleaseResultSchema,
      "POST",
      `/api/placements/${enc(placementId)}/release`,
      attemptIds ? { attemptIds } : {},
    )
  ).body;

export const closeAttempt = submitAttempt;

export const fetchQuizForStaff = async (placementId: string) =>
  (await callJsonWithStatus(QuizSchema, "GET", `/api/placements/${enc(placementId)}/quiz`)).body;

// Staff: the automatic grader (apps/api routes/grading.ts).

const placementBase = (placementId: string) => `/api/placements/${enc(placementId)}`;

export const fetchGradingStatus = async (placementId: string, signal?: AbortSignal) =>
  (await callJsonWithStatus(GradingStatusSchema, "GET", `${placementBase(placementId)}/grading`, undefined, signal))
    .body;

/** Every failed grading job of the placement, queued again. */
export const retryPlacementGrading = async (placementId: string) =>
  (await callJsonWithStatus(RetryResultSchema, "POST", `${placementBase(placementId)}/grading/retry`)).body;

export const retryGradingJob = async (jobId: string) =>
  (await callJsonWithStatus(RetryResultSchema, "POST", `/api/grading-jobs/${enc(jobId)}/retry`)).body;

export const fetchScoreHistory = async (attemptId: string, questionId: string, signal?: AbortSignal) =>
  (
    await callJsonWithStatus(
      ScoreHistorySchema,
      "GET",
      `${attemptBase(attemptId, questionId)}/history`,
      undefined,
      signal,
    )
  ).body.changes;

export const fetchRegrades = async (placementId: string, signal?: AbortSignal) =>
  (await callJsonWithStatus(RegradeListSchema, "GET", `${placementBase(placementId)}/regrades`, undefined, signal))
    .body;

/** A regrade's preview (201); nothing changes until it is applied. */
export const createRegrade = async (placementId: string, request: z.input<typeof NewRegradeSchema>) =>
  (
    await callJsonWithStatus(
      RegradeSchema,
      "POST",
      `${placementBase(placementId)}/regrades`,
      NewRegradeSchema.parse(request),
    )
  ).body;

export const fetchRegrade = async (placementId: string, regradeId: string, signal?: AbortSignal) =>
  (
    await callJsonWithStatus(
      RegradeSchema,
      "GET",
      `${placementBase(placementId)}/regrades/${enc(regradeId)}`,
      undefined,
      signal,
    )
  ).body;

/** Instructors only; a 409 when the preview is not ready (or was applied or cancelled meanwhile). */
export const applyRegrade = async (placementId: string, regradeId: string) =>
  (await callJsonWithStatus(RegradeSchema, "POST", `${placementBase(placementId)}/regrades/${enc(regradeId)}/apply`))
    .body;

export const cancelRegrade = async (placementId: string, regradeId: string) =>
  (await callJsonWithStatus(RegradeSchema, "POST", `${placementBase(placementId)}/regrades/${enc(regradeId)}/cancel`))
    .body;

export const fetchSessionInfo = async () => (await callJsonWithStatus(SessionInfoSchema, "GET", "/api/session")).body;

/** The course roster from the LMS (LTI NRPS), where the LTI routes offer it; null where they do not. */
export async function fetchRosterStudents(): Promise<{ userId: string; displayName: string }[] | null> {
  const res = await fetch("/api/roster", { credentials: "same-origin" });
  if (!res.ok) return null;
  const parsed = RosterStudentsSchema.safeParse(await res.json());
  if (!parsed.success) return null;
  return parsed.data.members.flatMap((m) =>
    m.role === "student" && m.userId && m.status !== "deleted"
      ? [{ userId: m.userId, displayName: m.displayName }]
      : [],
  );
}
