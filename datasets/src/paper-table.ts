// The data sets of the paper's Table 1, by the paper's own names, split as the paper splits them: the study
// component's and the quiz's. The catalogue's `paper.for` fields name these; the README lists which are covered.
export const PAPER_STUDY: readonly string[] = [
  "Argon Bubble",
  "Buckyball",
  "Climate (SALT)",
  "Climate (TEMP)",
  "Frog",
  "Ionization (H)",
  "Ionization (PD)",
  "Northridge Earthquake",
  "Skull",
  "Solar Plume",
  "Supernova",
  "Visible Woman",
  "Vortex",
];

export const PAPER_QUIZ: readonly string[] = [
  "Atmospheric",
  "Bonsai",
  "Combustion (HR)",
  "Combustion (OH)",
  "Five Jets",
  "Foot",
  "Hurricane Isabel (VAPOR)",
  "Hurricane Isabel (WSMAG)",
  "Lobster",
  "Tornado",
  "UNC Brain",
];

export const PAPER_TABLE_1: readonly string[] = [...PAPER_STUDY, ...PAPER_QUIZ];
