// Sharing volumes made of several files, against a real server, Postgres, tus and the catalogue's importer and
// build: the browser packs a DICOM series or a detached header with its data file into one zip (packVolumeFiles,
// the function the share panel uses), the server's importer unpacks it, and the built volume has the grid of the
// files; a series with a slice left out and a header without its data file are refused with the importer's
// message (no server path in it); a quiz that names another course's volume is not published.
import { readdirSync, readFileSync, mkdtempSync, rmSync } from "node:fs";
import { tmpdir } from "node:os";
import { join, resolve } from "node:path";
import type {
  CourseQuizDraft,
  CourseVolume,
  CourseVolumeList,
  CreatedQuiz,
  DatasetView,
  ParameterTask,
  PublishedVersion,
} from "@volumevisual/quiz-schema";
import { packedName, packVolumeFiles, type PackableFile } from "@volumevisual/volume";
import { afterAll, beforeAll, describe, expect, inject, it } from "vitest";
import { repoRoot } from "../db/migrations.ts";
import { currentQuizVersionId, quizVersion } from "../quiz/quiz-store.ts";
import type { Client } from "../testing/clients.ts";
import { PAPER_QUIZ, testCourse, type TestCourse } from "../testing/course.ts";
import { startTestServer, type TestServer } from "../testing/test-server.ts";
import { waitFor } from "../testing/wait.ts";
import { shareVolume } from "./testing/tus-client.ts";

const SERIES = resolve(repoRoot, "e2e/fixtures/dicom-series");
const seriesFiles = (): PackableFile[] =>
  readdirSync(SERIES)
    .sort()
    .map((n) => ({ name: `series/${n}`, bytes: new Uint8Array(readFileSync(join(SERIES, n))), lastModified: 0 }));

let server: TestServer;
let dataDir: string;
let course: TestCourse;
let other: TestCourse;
let seriesId = "";

type ErrorBody = { error: { code: string; message: string; details?: unknown } };

beforeAll(async () => {
  dataDir = mkdtempSync(join(tmpdir(), "vv-course-volume-files-"));
  server = await startTestServer({ DATABASE_URL: inject("databaseUrl"), DATA_DIR: dataDir });
  course = await testCourse(server, "course-volume-files");
  other = await testCourse(server, "course-volume-files-other");
}, 60_000);
afterAll(async () => {
  await server?.close();
  if (dataDir) rmSync(dataDir, { recursive: true, force: true });
});

async function share(files: PackableFile[], title: string) {
  const zip = packVolumeFiles(files);
  const filename = packedName(files.map((f) => f.name));
  // No description, as the share panel sends it when the field is left empty.
  const reply = await shareVolume(server, course.instructor, zip, { filename, title, description: "" });
  return { reply, zip, filename, volume: (reply.json as { volume?: CourseVolume } | undefined)?.volume };
}

/** The built outputs of a course volume, once its build is done. */
async function built(who: Client, id: string) {
  const view = await who.call<DatasetView>("GET", `/api/datasets/${id}`);
  expect(view.status).toBe(200);
  await waitFor(
    `the build of ${id}`,
    async () => (await who.call("GET", `/api/datasets/${id}/variables/value/stats.json`)).status === 200,
    60_000,
  );
  return view.body;
}

describe("sharing a volume of several files", () => {
  it("accepts a zipped DICOM series and builds a volume of its grid, counting the zip's bytes", async () => {
    const { reply, zip, filename, volume } = await share(seriesFiles(), "Phantom series");
    expect(filename).toBe("series.zip");
    expect(reply.status, reply.text).toBe(200);
    expect({ dims: volume?.dims, type: volume?.voxelType, bytes: volume?.bytes, file: volume?.fileName }).toEqual({
      dims: [32, 32, 12],
      type: "int16",
      bytes: zip.length,
      file: "series.zip",
    });
    seriesId = volume!.id;
    const view = await built(course.instructor, seriesId);
    expect([view.dims, view.spacing, view.variables[0]?.range]).toEqual([
      [32, 32, 12],
      [0.8, 0.8, 2.5],
      [-1000, 1000],
    ]);
    const list = await course.instructor.call<CourseVolumeList>("GET", "/api/course-volumes");
    expect(list.body.quota.usedBytes).toBe(zip.length);
  }, 90_000);

  it("accepts a detached-header NRRD packed with its data file", async () => {
    const voxels = Uint8Array.from({ length: 20 * 16 * 6 }, (_, i) => (i * 13) % 256);
    const header =
      "NRRD0004\ntype: uint8\ndimension: 3\nsizes: 20 16 6\nspacings: 1 1.5 3\nencoding: raw\ndata file: ./knee.raw\n\n";
    const { reply, volume } = await share(
      [
        { name: "knee.nhdr", bytes: new TextEncoder().encode(header) },
        { name: "knee.raw", bytes: voxels },
      ],
      "Knee",
    );
    expect(reply.status, reply.text).toBe(200);
    expect([volume?.dims, volume?.voxelType, volume?.fileName]).toEqual([[20, 16, 6], "uint8", "knee.zip"]);
    // Its entry, as students get it (its build is the series' pipeline above).
    const { body: view } = await course.instructor.call<DatasetView>("GET", `/api/datasets/${volume!.id}`);
    expect([view.dims, view.spacing, view.variables[0]?.range]).toEqual([
      [20, 16, 6],
      [1, 1.5, 3],
      [0, 255],
    ]);
  }, 90_000);

  it("refuses a series with a slice left out, and a header without its data file, with the importer's message", async () => {
    const gappy = seriesFiles().filter((f) => !f.name.endsWith("IM0006.dcm"));
    const { reply } = await share(gappy, "Gappy");
    expect([reply.status, reply.error?.code]).toEqual([422, "volume_refused"]);
    expect(reply.error?.message).toBe(
      'series.zip was not shared: DICOM: a slice is missing between "series/IM0005.dcm" and "series/IM0007.dcm" ' +
        "(5.000 apart along the slice normal, the other slices 2.500): give the whole series. " +
        "Nothing of it was kept; fix the file and share it again.",
    );
    const header = "NRRD0004\ntype: uint8\ndimension: 3\nsizes: 2 2 2\nencoding: raw\ndata file: lone.raw\n\n";
    const lone = await shareVolume(server, course.instructor, new TextEncoder().encode(header), {
      filename: "lone.nhdr",
      title: "Lone header",
    });
    expect([lone.status, lone.error?.code]).toEqual([422, "volume_refused"]);
    expect(lone.error?.message).toBe(
      "lone.nhdr was not shared: volume: cannot read lone.raw (no such file). Nothing of it was kept; fix the file and share it again.",
    );
    const list = await course.instructor.call<CourseVolumeList>("GET", "/api/course-volumes");
    expect(list.body.volumes.map((v) => v.title).sort()).toEqual(["Knee", "Phantom series"]);
  }, 90_000);
});

describe("publishing a quiz on a shared volume", () => {
  let task: ParameterTask;
  beforeAll(async () => {
    const db = server.ctx.db();
    const { quiz } = await quizVersion(db, await currentQuizVersionId(db, PAPER_QUIZ));
    task = quiz.questions.find((q): q is ParameterTask => q.id === "q18" && q.kind === "parameter-task")!;
  });

  /** The task with every data set reference moved to `id`. */
  const onDataset = (id: string): ParameterTask => {
    const move = (v: unknown): unknown => {
      if (Array.isArray(v)) return v.map(move);
      if (v === null || typeof v !== "object") return v;
      return Object.fromEntries(Object.entries(v).map(([k, x]) => [k, k === "dataset" ? { id } : move(x)]));
    };
    return move(task) as ParameterTask;
  };

  async function publishWith(who: Client, question: ParameterTask) {
    const made = await who.call<CreatedQuiz>("POST", "/api/authoring/quizzes", { title: "On a shared volume" });
    const d = (await who.call<CourseQuizDraft>("GET", `/api/authoring/quizzes/${made.body.id}`)).body;
    const saved = await who.call("PUT", `/api/authoring/quizzes/${made.body.id}/draft`, {
      draft: { ...d.draft, questions: [question] },
      baseUpdatedAt: d.draftUpdatedAt,
    });
    expect(saved.status).toBe(200);
    return who.call<PublishedVersion & ErrorBody>("POST", `/api/authoring/quizzes/${made.body.id}/publish`, {
      acceptUntestedOrUnfair: true,
    });
  }

  it("refuses another course's volume, naming each place, and publishes on the course's own", async () => {
    expect(seriesId).not.toBe("");
    const refused = await publishWith(other.instructor, onDataset(seriesId));
    expect([refused.status, refused.body.error.code]).toEqual([422, "dataset_not_in_course"]);
    expect(refused.body.error.message).toBe(
      "3 places use volumes not shared to this course; choose one of this course's data sets.",
    );
    const issues = (refused.body.error.details as { issues: { path: (string | number)[]; message: string }[] }).issues;
    expect(issues.map((i) => i.path.join("."))).toEqual([
      "questions.0.scene.dataset.id",
      "questions.0.scene.initial.dataset.id",
      "questions.0.reference.dataset.id",
    ]);
    expect(issues[0]!.message).toBe(
      `"${seriesId}" is not a volume shared to this course (another course's, or one deleted since): choose one of this course's data sets`,
    );
    // No version was made.
    expect(await server.ctx.db().quizVersion.count({ where: { quiz: { courseId: other.courseId } } })).toBe(0);

    const ours = await publishWith(course.instructor, onDataset(seriesId));
    expect([ours.status, ours.body.number]).toEqual([201, 1]);
    // A deleted volume is no better than another course's: deleting is refused while the version uses it, so
    // an unfinished upload of the course stands in for a volume that is not ready.
    const pending = await server.ctx.db().courseVolume.create({
      data: {
        id: "course-pendingup001",
        courseId: course.courseId,
        createdById: course.instructor.userId,
        fileName: "x.nrrd",
        title: "Pending",
        bytes: 10n,
      },
    });
    const notReady = await publishWith(course.instructor, onDataset(pending.id));
    expect([notReady.status, notReady.body.error.code]).toEqual([422, "dataset_not_in_course"]);
  }, 60_000);
});
