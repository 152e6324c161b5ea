// Tailwind 3.0.23 configuration equivalent to the play-CDN script Snakemake's report loads
// ("3.0.23?plugins=forms@0.4.0,typography@0.5.2"): default theme, forms + typography plugins.
// The play CDN generates CSS from the live DOM; here the class names are taken from Snakemake's
// report template files instead.  install-assets sets SNAKEMAKE_REPORT_TEMPLATE to that directory.
const path = require("path");

const template = process.env.SNAKEMAKE_REPORT_TEMPLATE;
if (!template) {
  throw new Error("SNAKEMAKE_REPORT_TEMPLATE is not set (run workflow/report/install-assets)");
}

module.exports = {
  content: [
    path.join(template, "index.html.jinja2"),
    path.join(template, "components", "*.js"),
  ],
  theme: { extend: {} },
  plugins: [require("@tailwindcss/forms"), require("@tailwindcss/typography")],
};
