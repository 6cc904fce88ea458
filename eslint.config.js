// ESLint with type information for the whole monorepo. Besides the usual checks it enforces the dependency
// direction of ARCHITECTURE.md ("Who may import whom"): apps may import packages, never the other way; volume,
// quiz-schema and the test LMS import no other workspace; the renderer stays free of React and zustand; quiz-schema
// depends on zod alone; the data set pipeline takes only the renderer's pure core; packages find the catalogue
// through the root their caller gives; nothing imports the browser tests. eslint.boundaries.test.ts proves these
// rules fire.
import js from "@eslint/js";
import prettier from "eslint-config-prettier";
import reactHooks from "eslint-plugin-react-hooks";
import globals from "globals";
import tseslint from "typescript-eslint";

/** A workspace, by its package name or by a relative path into its folder. */
const workspace = (name, message) => ({
  group: [`@volumevisual/${name}`, `@volumevisual/${name}/*`, `**/${name}/**`],
  message,
});

const appImports = [
  {
    group: ["@volumevisual/api", "@volumevisual/api/*", "@volumevisual/web", "@volumevisual/web/*", "**/apps/**"],
    message: "Packages must not import apps (apps -> packages only).",
  },
];
const e2eImports = workspace(
  "e2e",
  "Nothing imports the browser tests (e2e/); code they share with other tests lives in a package (packages/test-lms).",
);
const testLmsImports = workspace(
  "test-lms",
  "Only tests use the test LMS: the API's *.test.ts files and testing/ folders, and e2e/.",
);
const datasetsImports = workspace(
  "datasets",
  "Packages do not import the data set catalogue's package: the app passes them the catalogue root.",
);
const packageImports = [...appImports, e2eImports, testLmsImports, datasetsImports];
/** volume, quiz-schema and the test LMS: "import no other workspace". */
const leafImports = (self) => [
  ...packageImports,
  ...["quiz-schema", "volume", "renderer"]
    .filter((name) => name !== self)
    .map((name) => workspace(name, `${self} imports no other workspace (ARCHITECTURE.md, "Who may import whom").`)),
];
// A relative path out of a package into datasets/ (`new URL("../../datasets/", import.meta.url)`) finds the
// catalogue behind its caller's back; the caller passes the root instead (DATASETS_ROOT in the API).
// (esquery's regular expressions cannot hold "/", so \x2F stands for it.)
const datasetsPath = String.raw`(^|\x2F)\.\.\x2F(.*\x2F)?datasets(\x2F|$)`;
const datasetsPathMessage =
  "Packages do not find the data set catalogue by a path of their own: take its root from the caller.";

export default tseslint.config(
  {
    ignores: [
      "**/node_modules/**",
      "**/dist/**",
      "**/generated/**",
      ".data/**",
      "**/.cache/**",
      "coverage/**",
      "test-results/**",
      "playwright-report/**",
    ],
  },
  js.configs.recommended,
  ...tseslint.configs.recommendedTypeChecked,
  {
    languageOptions: {
      parserOptions: {
        projectService: { allowDefaultProject: ["*.js", "*.mjs", "scripts/*.mjs", "scripts/lib/*.mjs"] },
        tsconfigRootDir: import.meta.dirname,
      },
      globals: { ...globals.node },
    },
    rules: {
      "@typescript-eslint/no-floating-promises": "error",
      "@typescript-eslint/consistent-type-imports": ["error", { fixStyle: "inline-type-imports" }],
      "@typescript-eslint/no-unused-vars": [
        "error",
        { argsIgnorePattern: "^_", varsIgnorePattern: "^_", caughtErrors: "none" },
      ],
      "@typescript-eslint/restrict-template-expressions": ["error", { allowNumber: true, allowBoolean: true }],
      eqeqeq: ["error", "always"],
      "no-console": "off",
    },
  },
  {
    files: ["**/*.mjs", "**/*.js"],
    ...tseslint.configs.disableTypeChecked,
  },
  {
    files: ["apps/web/**/*.{ts,tsx}", "packages/renderer/**/*.ts"],
    languageOptions: { globals: { ...globals.browser } },
  },
  {
    files: ["apps/web/**/*.{ts,tsx}"],
    plugins: { "react-hooks": reactHooks },
    rules: { ...reactHooks.configs.recommended.rules },
  },
  {
    files: ["packages/**/*.ts"],
    rules: { "no-restricted-imports": ["error", { patterns: packageImports }] },
  },
  {
    files: ["packages/**/*.ts"],
    // Tests and benchmarks may read the shipped files; what ships takes the root from its caller.
    ignores: ["**/*.test.ts", "**/bench/**", "**/scripts/bench.ts"],
    rules: {
      "no-restricted-syntax": [
        "error",
        { selector: `Literal[value=/${datasetsPath}/]`, message: datasetsPathMessage },
        { selector: `TemplateElement[value.raw=/${datasetsPath}/]`, message: datasetsPathMessage },
      ],
    },
  },
  {
    files: ["packages/volume/**/*.ts"],
    rules: { "no-restricted-imports": ["error", { patterns: leafImports("volume") }] },
  },
  {
    // The test LMS stands for the world outside: built from the LTI specs alone, it shares no code with the tool,
    // so the tool's tests cannot pass by agreeing with themselves.
    files: ["packages/test-lms/**/*.ts"],
    rules: { "no-restricted-imports": ["error", { patterns: leafImports("test-lms") }] },
  },
  {
    files: ["packages/quiz-schema/**/*.ts"],
    rules: { "no-restricted-imports": ["error", { patterns: leafImports("quiz-schema") }] },
  },
  {
    files: ["packages/renderer/**/*.ts"],
    rules: {
      "no-restricted-imports": [
        "error",
        {
          patterns: [
            ...packageImports,
            {
              group: ["react", "react/*", "react-dom", "react-dom/*", "zustand", "zustand/*"],
              message: "The renderer knows nothing of React or zustand: it is driven through its own API.",
            },
          ],
        },
      ],
    },
  },
  {
    files: ["packages/quiz-schema/**/*.ts"],
    // Tests run in Vitest and may use it; what ships depends on zod alone.
    ignores: ["**/*.test.ts"],
    rules: {
      "no-restricted-imports": [
        "error",
        {
          patterns: [
            ...leafImports("quiz-schema"),
            { regex: "^(?!zod(/|$)|\\.\\.?/)", message: "quiz-schema depends on zod alone." },
          ],
        },
      ],
    },
  },
  {
    // The catalogue's pipeline runs in Node without a browser: from the renderer it takes the pure core only (the
    // CPU reference renderer for previews, quaternions for default views).
    files: ["datasets/**/*.ts"],
    rules: {
      "no-restricted-imports": [
        "error",
        {
          patterns: [
            ...appImports,
            e2eImports,
            testLmsImports,
            {
              regex: "^@volumevisual/renderer(?!/core$)(/|$)",
              message: "The data set pipeline takes only @volumevisual/renderer/core from the renderer (no browser).",
            },
            { group: ["**/packages/**"], message: "Import other workspaces by their package name." },
          ],
        },
      ],
    },
  },
  {
    files: ["apps/**/*.{ts,tsx}"],
    rules: { "no-restricted-imports": ["error", { patterns: [e2eImports, testLmsImports] }] },
  },
  {
    files: ["apps/api/**/*.test.ts", "apps/api/src/**/testing/**/*.ts"],
    rules: { "no-restricted-imports": ["error", { patterns: [e2eImports] }] },
  },
  prettier,
);
