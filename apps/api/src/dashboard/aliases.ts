// Anonymous grading and the order "next" visits students both come from the placement's secret `gradingSalt`
// (prisma/schema.prisma ResourceLink): an HMAC of the student's id under it. The alias is stable for a placement,
// differs between placements (a TA cannot match students across quizzes), and cannot be turned back into the
// student without the salt, which never leaves the server. The order is the same for every TA and every visit, so
// two TAs splitting a question see the same sequence, and it is not alphabetical, so early and late names are
// graded with equally fresh eyes.
import { createHmac } from "node:crypto";

// Crockford's base 32 without the letters that read as digits (I, L, O, U).
const ALPHABET = "0123456789ABCDEFGHJKMNPQRSTVWXYZ";

function digest(salt: string, purpose: string, userId: string): Buffer {
  return createHmac("sha256", salt).update(`${purpose}\0${userId}`).digest();
}

/** "Student 7K3QX": five base-32 characters, 2^25 values, so a class of 1,000 collides with odds about 1 in 67. */
export function studentAlias(salt: string, userId: string): string {
  const d = digest(salt, "alias", userId);
  let out = "";
  for (let i = 0; i < 5; i++) out += ALPHABET[d[i]! & 31];
  return `Student ${out}`;
}

/** A sort key for the stable random order of students in one placement (compare as strings). */
export function gradingOrderKey(salt: string, userId: string): string {
  return digest(salt, "order", userId).toString("hex");
}
