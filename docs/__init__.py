"""The documentation site's build tools (``python -m docs.build``); not part of tweenlib."""
