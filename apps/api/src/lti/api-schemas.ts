// The LTI parts of the JSON API: grade deliveries per placement (what the LMS has been sent, and what failed) and
// the course roster from the LMS. Registered by name for /api/openapi.json. The grade deliveries' schemas live in
// quiz-schema (api/grade-deliveries.ts), since the web app parses the same reply.
import { GradeDeliveryListSchema, GradeDeliveryRetrySchema } from "@volumevisual/quiz-schema";
import { z } from "zod";
import { named } from "../http/openapi.ts";

export {
  DeliveryOutcomeSchema,
  GradeDeliveryListSchema,
  GradeDeliveryStudentSchema,
  type GradeDeliveryList,
} from "@volumevisual/quiz-schema";
export const RetryResultSchema = GradeDeliveryRetrySchema;

export const RosterSchema = z.object({
  syncedAt: z.iso.datetime().nullable(),
  error: z.string().nullable(),
  members: z.array(
    z.object({
      subject: z.string(),
      userId: z.uuid().nullable(),
      displayName: z.string(),
      email: z.string().nullable(),
      role: z.enum(["student", "ta", "instructor"]),
      ltiRoles: z.array(z.string()),
      status: z.enum(["active", "inactive", "deleted"]),
    }),
  ),
});

for (const [schema, id] of [
  [GradeDeliveryListSchema, "GradeDeliveryList"],
  [RetryResultSchema, "GradeDeliveryRetry"],
  [RosterSchema, "Roster"],
] as const)
  if (!named.get(schema)) named.add(schema, { id });
