# The documentation site: `python -m docs.build` (figures, gallery animations, then
# `mkdocs build --strict`; any warning or broken link fails).
#
# Why mkdocs-material with mkdocstrings: the pages are Markdown like the README (one syntax
# for both, and tests/test_docs.py runs their Python blocks the way tests/test_readme.py runs
# the README's), mkdocstrings renders the API reference from the docstrings the doctests
# already check, and the theme has a built-in offline search. Sphinx would mean a second
# markup (reST) for the hand-written pages.
#
# Nothing is fetched at build or reading time: no web fonts (font: false), no social cards,
# maths written in Unicode (no MathJax from a CDN), and the `offline` plugin so the built
# site works opened from disk (file://).
site_name: tweenlib
site_description: Tweening, easing, interpolation and splines for Python games
docs_dir: docs
site_dir: site
use_directory_urls: false
strict: true
exclude_docs: |
  *.py
  __pycache__/

theme:
  name: material
  font: false
  features:
    - navigation.sections
    - navigation.top
    - content.code.copy
  palette:
    - scheme: slate
      primary: indigo
      accent: amber

plugins:
  - search
  - offline
  - mkdocstrings:
      default_handler: python
      handlers:
        python:
          paths: [.]
          options:
            docstring_style: null
            extensions:
              - docs/doctest_blocks.py
            show_source: false
            show_root_heading: true
            show_root_full_path: true
            show_signature_annotations: true
            separate_signature: true
            members_order: source
            filters: ["!^_"]
            show_submodules: false
            heading_level: 2
            merge_init_into_class: true
            # Every class entry lists every public member a user can call on it, also those
            # from its bases: most come from private ones (the mixins `_controls.Controls`
            # and `_loops.Loops` of every animation, the Tweener's `_making`, `_finding`,
            # ..., the curves' `_Piecewise` and `_operations`, `_keyframes.Keyframed`),
            # which have no entry of their own.
            inherited_members: true

markdown_extensions:
  - admonition
  - attr_list
  - tables
  - toc:
      permalink: true
  - pymdownx.highlight
  - pymdownx.superfences
  - pymdownx.inlinehilite

validation:
  omitted_files: warn
  absolute_links: warn
  unrecognized_links: warn
  anchors: warn

nav:
  - Home: index.md
  - Tutorials:
      - First tween in a pygame loop: tutorials/first-tween.md
      - Paths and followers: tutorials/paths.md
      - Timelines and callbacks: tutorials/timelines.md
      - Step-toward motion: tutorials/step-toward.md
      - Colour: tutorials/colour.md
      - Batches for thousands of sprites: tutorials/batches.md
      - Pausing, slow motion, frame rates: tutorials/time.md
  - Explanations:
      - Blending and the knob: explain/blending.md
      - Bezier curves and de Casteljau: explain/bezier.md
      - Hermite curves: explain/hermite.md
      - Catmull-Rom, Cardinal, Kochanek–Bartels: explain/cardinal.md
      - B-splines: explain/bspline.md
      - Continuity C and G: explain/continuity.md
      - Arc length and constant speed: explain/arc-length.md
      - The time model: explain/time-model.md
      - Colour spaces: explain/colour-spaces.md
      - Easings: explain/easings.md
  - Coming from…:
      - pytweening: coming-from/pytweening.md
      - GSAP: coming-from/gsap.md
      - DOTween: coming-from/dotween.md
      - Godot: coming-from/godot.md
      - Unity: coming-from/unity.md
  - Gallery: gallery.md
  - Design (architecture): architecture.md
  - API reference:
      - tweenlib: reference/tweenlib.md
      - tweenlib.easing: reference/easing.md
      - tweenlib.interpolate: reference/interpolate.md
      - tweenlib.curves: reference/curves.md
      - tweenlib.paths: reference/paths.md
      - tweenlib.tween: reference/tween.md
      - tweenlib.motion: reference/motion.md
      - tweenlib.batch: reference/batch.md
      - tweenlib.follow: reference/follow.md
      - tweenlib.pygame_glue: reference/pygame_glue.md
      - tweenlib.typing: reference/typing.md
