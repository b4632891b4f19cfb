site_name: hbird
site_description: A MuJoCo testbench for iterative learning control of a quadrotor on a test stand
docs_dir: docs
site_dir: build/site
theme:
  name: readthedocs
  navigation_depth: 3
strict: true
use_directory_urls: false
markdown_extensions:
  - tables
  - toc:
      permalink: true
  - admonition
nav:
  - Home: index.md
  - Tutorial:
      - Ten minutes with hbird: tutorial/ten-minutes.md
  - How-to guides:
      - Writing a scenario: how-to/writing-a-scenario.md
      - References and events: how-to/references-and-events.md
      - Your own law (plugin, Python): how-to/plugin-law.md
      - The real rig: how-to/rig-bridge.md
      - Model-mismatch sweeps: how-to/sweeps.md
      - Fitting to measured data: how-to/fitting.md
      - Videos and plots: how-to/videos-and-plots.md
      - Reports: how-to/reports.md
      - The report page and replay: reports.md
  - Reference:
      - Shipped scenarios: reference/scenarios.md
      - Scenario keys: reference/scenario-keys.md
      - Laws: reference/laws.md
      - Command line: reference/cli.md
      - The run directory: reference/run-directory.md
      - Rig files and state: rig.md
      - Results are one run's: results.md
      - Errors and exit codes: errors.md
      - Files from others (trust): trust.md
      - Plugin ABI: plugins.md
  - Explanation:
      - Learning laws: explanation/learning-laws.md
      - Point-to-point learning: point-to-point.md
      - Learning within the limits: constrained.md
      - Reproducing the paper: explanation/paper-results.md
      - How faithful is the twin: explanation/faithful.md
      - The model: explanation/model.md
      - The stand: explanation/stand.md
      - Disturbances: explanation/disturbances.md
      - Controller models: explanation/controller-models.md
      - Robustness (certified region): robustness.md
      - A controller model from data: identify.md
  - Developers:
      - Architecture: architecture.md
      - Tests and CI: developer/testing.md
      - Benchmarks: developer/benchmarks.md
      - Layout: developer/layout.md
