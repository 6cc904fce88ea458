// Placing a quiz in the course from the web app (apps/api routes/placement-create.ts): the quizzes the course may
// place, and a new placement. Replies are parsed with the shared schemas; errors become HttpError with the server's
// code and message.
import {
  NewPlacementSchema,
  PlaceableQuizListSchema,
  PlacementSchema,
  type Placement,
} from "@volumevisual/quiz-schema";
import type { z } from "zod";
import { callJson } from "../lib/http/call-json.ts";

export const fetchPlaceableQuizzes = (signal?: AbortSignal) =>
  callJson(PlaceableQuizListSchema, "GET", "/api/placeable-quizzes", undefined, signal);

export const placeQuiz = (input: z.input<typeof NewPlacementSchema>): Promise<Placement> =>
  callJson(PlacementSchema, "POST", "/api/placements", NewPlacementSchema.parse(input));
