// Who is signed in. A session belongs to one user in one course with one role, as an LTI launch gives them; the
// development sign-in creates the same kind of session in a demo course.
import { z } from "zod";
import { DISPLAY_NAME_MAX, storableText } from "../text.ts";

export const CourseRoleSchema = z.enum(["student", "ta", "instructor"]);
export type CourseRole = z.infer<typeof CourseRoleSchema>;

export const SessionInfoSchema = z.object({
  user: z.object({ id: z.uuid(), displayName: z.string() }),
  course: z.object({ id: z.uuid(), title: z.string() }),
  role: CourseRoleSchema,
  expiresAt: z.iso.datetime(),
});
export type SessionInfo = z.output<typeof SessionInfoSchema>;

export const DevSignInRequestSchema = z.object({
  /** Any name; the same name signs in as the same demo user again. */
  name: storableText(
    z.string().trim().min(1, "type a name").max(DISPLAY_NAME_MAX, `at most ${DISPLAY_NAME_MAX} characters`),
  ).refine((s) => /[\p{L}\p{N}]/u.test(s), "must contain a letter or a digit"),
  role: CourseRoleSchema,
});
export type DevSignInRequest = z.output<typeof DevSignInRequestSchema>;

/** What the sign-in page needs: whether the development sign-in is on, and who is signed in already (if anyone). */
export const DevSignInInfoSchema = z.object({
  enabled: z.boolean(),
  /** The demo course; null when the development sign-in is off. */
  course: z.object({ title: z.string() }).nullable(),
  roles: z.array(CourseRoleSchema),
  session: SessionInfoSchema.nullable(),
});
export type DevSignInInfo = z.output<typeof DevSignInInfoSchema>;
