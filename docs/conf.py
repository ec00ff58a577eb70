"""Sphinx configuration of the wahwah docs: ``sphinx-build -W -b html docs docs/_build/html``."""

import pathlib
import sys

HERE = pathlib.Path(__file__).resolve().parent
sys.path.insert(0, str(HERE / "_ext"))

project = "wahwah"
author = "the wahwah developers"
copyright = "2026, the wahwah developers"

extensions = [
    "myst_nb",  # MyST Markdown pages and MyST notebooks (tutorials), executed at build time
    "sphinx.ext.autodoc",
    "sphinx.ext.napoleon",
    "schema_reference",  # docs/reference/{config,device}.md from the JSON schemas
    "api_pages",  # docs/api/<layer>.md: every module of src/wahwah
]
source_suffix = {".md": "myst-nb"}
exclude_patterns = ["_build", "README.md", "jupyter_execute", ".jupyter_cache"]
myst_enable_extensions = ["colon_fence", "dollarmath"]
myst_heading_anchors = 4
suppress_warnings = ["myst.header",  # the moved modelling pages keep config/README.md's headings
                    "myst-nb.lexer"]  # only without execution (nb_execution_mode=off): no kernel names the language

# Tutorials run from the repository root (paths such as config/devices/... as a user types them).
nb_execution_mode = "force"
nb_execution_in_temp = False
nb_execution_timeout = 120
nb_execution_raise_on_error = True
nb_execution_show_tb = True
nb_merge_streams = True  # a command's output as one block
nb_kernel_rgx_aliases = {".*": "python3"}

autodoc_default_options = {"members": True, "undoc-members": False, "show-inheritance": False}
autodoc_typehints = "description"
autodoc_member_order = "bysource"
napoleon_google_docstring = True
napoleon_numpy_docstring = True

html_theme = "furo"
html_title = "wahwah"
