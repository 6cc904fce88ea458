// The Express application: request ids and logs first, then probes, the API, the web app, and one error handler.
import express, { type Express, type RequestHandler } from "express";
import type { AppContext } from "./context.ts";
import { apiNotFound, errorHandler } from "./http/errors.ts";
import { requestContext } from "./http/request-context.ts";
import { redactUrl } from "./logger.ts";
import { healthRoutes } from "./routes/health.ts";
import { apiRoutes } from "./routes/index.ts";
import { ltiRoutes } from "./routes/lti.ts";
import { webAppRoutes } from "./routes/static.ts";

/** API replies are data, never a page: nothing may run in them or frame them. */
const apiHeaders: RequestHandler = (_req, res, next) => {
  res.setHeader("Content-Security-Policy", "default-src 'none'; frame-ancestors 'none'; base-uri 'none'");
  next();
};

export function createApp(ctx: AppContext): Express {
  const app = express();
  app.disable("x-powered-by");
  app.set("trust proxy", "loopback, linklocal, uniquelocal");
  app.use(requestContext());
  app.use((_req, res, next) => {
    // Every reply is what its Content-Type says: a browser never runs a JSON reply or a data file as a script.
    res.setHeader("X-Content-Type-Options", "nosniff");
    next();
  });
  app.use((req, res, next) => {
    const started = process.hrtime.bigint();
    res.on("finish", () => {
      const ms = Number(process.hrtime.bigint() - started) / 1e6;
      const level = res.statusCode >= 500 ? "error" : "info";
      ctx.log[level](
        { method: req.method, path: redactUrl(req.originalUrl), status: res.statusCode, ms: Math.round(ms * 10) / 10 },
        "request",
      );
    });
    next();
  });
  app.use(healthRoutes(ctx));
  app.use("/api", apiHeaders, express.json({ limit: "1mb" }), apiRoutes(ctx), apiNotFound);
  app.use("/lti", ltiRoutes(ctx));
  app.use(webAppRoutes(ctx));
  app.use(errorHandler(ctx.log));
  return app;
}
