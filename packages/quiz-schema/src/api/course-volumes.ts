// Volumes an instructor shares to a course (apps/api/src/course-volumes/, routes/course-volumes.ts): the upload's
// metadata as the tus client sends it, the course's list with its quota, and the refusal of a delete while a
// published question uses the volume. The API serializes through these schemas and the web app parses with them.
import { z } from "zod";
import { storableText } from "../text.ts";

const instant = z.iso.datetime({ offset: true });

/** "course-" and 12 base-36 characters: a data set id no shipped entry has (those are words). */
export const COURSE_VOLUME_ID_PATTERN = /^course-[a-z0-9]{12}$/;
export const CourseVolumeIdSchema = z.string().regex(COURSE_VOLUME_ID_PATTERN, "not a course volume id");
export const isCourseVolumeId = (id: string): boolean => id.startsWith("course-");

/** The tus Upload-Metadata of a new upload (each value is text; the server validates it before anything is kept). */
export const CourseVolumeUploadMetadataSchema = z.object({
  filename: storableText(z.string().trim().min(1, "name the file").max(200, "at most 200 characters")),
  title: storableText(z.string().trim().min(1, "give the volume a title").max(80, "at most 80 characters")),
  description: storableText(z.string().trim().max(1500, "at most 1500 characters")).default(""),
});
export type CourseVolumeUploadMetadata = z.output<typeof CourseVolumeUploadMetadataSchema>;

export const CourseVolumeStateSchema = z.enum(["uploading", "ready"]);

export const CourseVolumeSchema = z.object({
  /** The data set id: GET /api/datasets/<id> and RenderParams.dataset.id name it. */
  id: z.string(),
  title: z.string(),
  description: z.string(),
  fileName: z.string(),
  /** The upload's length, which counts against the quota. */
  bytes: z.number().int(),
  state: CourseVolumeStateSchema,
  dims: z.tuple([z.number().int(), z.number().int(), z.number().int()]).nullable(),
  voxelType: z.string().nullable(),
  createdAt: instant,
  readyAt: instant.nullable(),
});
export type CourseVolume = z.output<typeof CourseVolumeSchema>;

/** GET /api/course-volumes: the course's volumes, newest first, and its quota. */
export const CourseVolumeListSchema = z.object({
  volumes: z.array(CourseVolumeSchema),
  quota: z.object({ bytes: z.number().int(), usedBytes: z.number().int() }),
});
export type CourseVolumeList = z.output<typeof CourseVolumeListSchema>;

/** The body of the final PATCH of an upload the importer accepted (tus-js-client's onSuccess reads it). */
export const CourseVolumeAcceptedSchema = z.object({ volume: CourseVolumeSchema });
export type CourseVolumeAccepted = z.output<typeof CourseVolumeAcceptedSchema>;

/** A published question that uses a volume: why it cannot be deleted (409 `volume_in_use`, in error.details). */
export const CourseVolumeUseSchema = z.object({ quizId: z.string(), quizTitle: z.string(), questionId: z.string() });
export type CourseVolumeUse = z.output<typeof CourseVolumeUseSchema>;
export const CourseVolumeInUseSchema = z.object({ uses: z.array(CourseVolumeUseSchema) });
