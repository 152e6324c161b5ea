"""Serve the resources Snakemake 7.21's HTML report downloads from local files instead.

Snakemake's report (snakemake/report/data/common.py: get_resource_as_string, called from
report/data/packages.py and the index.html.jinja2 template) fetches JavaScript libraries and
licence texts over the network with requests.get, so ``snakemake --report`` fails offline.
``patch()`` replaces that function with one that maps every URL Snakemake asks for to a file:

* JavaScript and licences of the npm packages in package.json -> node_modules/<pkg>/...
  (installed by ./install-assets, same versions as Snakemake's CDN URLs);
* the Tailwind play-CDN script -> .cache/tailwind.js, a small script that injects a stylesheet
  built by ./install-assets with the Tailwind 3.0.23 CLI (+ forms 0.4.0, typography 0.5.2) over
  Snakemake's report template;
* the snakemake and pygments licences -> the Debian packages' /usr/share/doc/*/copyright.

Relative names (template files such as "style.css") still go to Snakemake's own function.
Any other URL raises ``OfflineResourceError`` naming it; nothing ever reaches the network.

Usage (what workflow/scripts/report does)::

    import offline; offline.patch(); import snakemake; snakemake.main()
"""
from __future__ import annotations

from pathlib import Path

HERE = Path(__file__).resolve().parent
NODE_MODULES = HERE / "node_modules"
CACHE = HERE / ".cache"
INSTALL = HERE / "install-assets"

# URL (exactly as in Snakemake 7.21's report/data/packages.py) -> local file.
RESOURCES: dict[str, Path] = {
    # JavaScript inlined into the report.
    "https://cdn.tailwindcss.com/3.0.23?plugins=forms@0.4.0,typography@0.5.2": CACHE / "tailwind.js",
    "https://cdnjs.cloudflare.com/ajax/libs/react/18.2.0/umd/react.production.min.js":
        NODE_MODULES / "react/umd/react.production.min.js",
    "https://cdnjs.cloudflare.com/ajax/libs/react-dom/18.2.0/umd/react-dom.production.min.js":
        NODE_MODULES / "react-dom/umd/react-dom.production.min.js",
    "https://cdnjs.cloudflare.com/ajax/libs/vega/5.21.0/vega.js": NODE_MODULES / "vega/build/vega.js",
    "https://cdnjs.cloudflare.com/ajax/libs/vega-lite/5.2.0/vega-lite.js":
        NODE_MODULES / "vega-lite/build/vega-lite.js",
    "https://cdnjs.cloudflare.com/ajax/libs/vega-embed/6.20.8/vega-embed.js":
        NODE_MODULES / "vega-embed/build/vega-embed.js",
    # Licence texts shown in the report's "About" section.
    "https://raw.githubusercontent.com/snakemake/snakemake/main/LICENSE.md":
        Path("/usr/share/doc/snakemake/copyright"),
    "https://raw.githubusercontent.com/pygments/pygments/master/LICENSE":
        Path("/usr/share/doc/python3-pygments/copyright"),
    "https://raw.githubusercontent.com/tailwindlabs/tailwindcss/master/LICENSE":
        NODE_MODULES / "tailwindcss/LICENSE",
    "https://raw.githubusercontent.com/facebook/react/main/LICENSE": NODE_MODULES / "react/LICENSE",
    "https://raw.githubusercontent.com/vega/vega/main/LICENSE": NODE_MODULES / "vega/LICENSE",
    "https://raw.githubusercontent.com/vega/vega-lite/next/LICENSE": NODE_MODULES / "vega-lite/LICENSE",
    "https://raw.githubusercontent.com/vega/vega-embed/next/LICENSE": NODE_MODULES / "vega-embed/LICENSE",
    "https://raw.githubusercontent.com/tailwindlabs/heroicons/master/LICENSE":
        NODE_MODULES / "heroicons/LICENSE",
}


class OfflineResourceError(RuntimeError):
    """A report resource has no local copy (unknown URL, or assets not installed)."""


def missing() -> list[Path]:
    """Local files in RESOURCES that do not exist (empty when the assets are installed)."""
    return [p for p in RESOURCES.values() if not p.is_file()]


def local_path(url: str) -> Path:
    """The local file that stands in for ``url``; raises OfflineResourceError if there is none."""
    try:
        path = RESOURCES[url]
    except KeyError:
        raise OfflineResourceError(
            f"offline report: no local copy of {url} (add it to {Path(__file__).name}:RESOURCES)"
        ) from None
    if not path.is_file():
        hint = f"run {INSTALL}" if HERE in path.parents else "install the Debian package providing it"
        raise OfflineResourceError(f"offline report: {path} (for {url}) is missing: {hint}")
    return path


_patched = False


def patch() -> None:
    """Make Snakemake's report read its remote resources from local files. Idempotent."""
    global _patched
    if _patched:
        return
    from snakemake.common import is_local_file
    from snakemake.exceptions import WorkflowError
    import snakemake.report
    import snakemake.report.data.common as common
    import snakemake.report.data.packages as packages

    original = common.get_resource_as_string

    class OfflineReportError(WorkflowError, OfflineResourceError):
        pass

    def get_resource_as_string(path_or_uri):
        if is_local_file(path_or_uri):  # template files: Snakemake's own lookup, no network
            return original(path_or_uri)
        try:
            return local_path(path_or_uri).read_text(encoding="utf-8")
        except OfflineResourceError as e:
            # WorkflowError: Snakemake prints it as a one-line error and exits non-zero.
            raise OfflineReportError(str(e)) from None

    get_resource_as_string.__wrapped__ = original
    # packages.py and report/__init__.py bound the name at import time: replace every binding.
    for module in (common, packages, snakemake.report):
        module.get_resource_as_string = get_resource_as_string
    _patched = True
