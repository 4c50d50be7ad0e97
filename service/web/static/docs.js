// The API docs at /docs: Swagger UI, vendored (scripts/vendor_swagger.sh), reading this
// service's own OpenAPI document. No inline script, so the page's CSP allows scripts from
// this origin only.
window.ui = SwaggerUIBundle({
  url: "/openapi.json",
  dom_id: "#swagger-ui",
  deepLinking: true,
  presets: [SwaggerUIBundle.presets.apis],
  layout: "BaseLayout",
  validatorUrl: null,          // the default sends the spec to validator.swagger.io
  persistAuthorization: false,
});
