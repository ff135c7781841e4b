# Hostile uses of the command line (issue 11), run by tests/test_hostile_cli.py.
#
# Each case runs the installed `fuzzy-diag ARGS` in a fresh folder (the working
# directory; `outside/` beside it holds a file symlinks point at) under a memory, CPU
# and time limit, and must: exit 1, print every `expect` fragment, print no traceback,
# and leave every file and link of the tree as it was except the paths in `changes`
# (content, link target and inode compared).
#
# setup keys (all optional; paths relative to the working directory):
#   files:      {PATH: TEXT}            a file with this text
#   dirs:       [PATH]                  an empty folder
#   copy:       {PATH: REPO_PATH}       a copy of a file of this repository
#   replace:    {PATH: [[OLD, NEW]]}    text replaced in a file set up above
#   links:      {PATH: TARGET}          a symbolic link ({outside} is the outside folder)
#   hardlinks:  {PATH: EXISTING}        a hard link of a file set up above
#   fifos:      [PATH]                  a named pipe
#   readonly:   [PATH]                  chmod 0500 (the case is skipped as root)
# limits: {fsize: BYTES}                the largest file the command may write (a full disk)
# args may use {deep}: a --set value nested 1,000 lists deep, {long}: 20,000 characters,
# {longname}: a file name of 300 characters.

# -- outputs: never overwrite without --force ------------------------------------------
- name: plot-mf-onto-the-users-png
  setup: {files: {nav_mf.png: "the user's picture"}}
  args: [plot, mf, "builtin:navigation", -o, nav_mf.png]
  expect: [nav_mf.png, "exists; not overwriting", "--force"]

- name: plot-mf-default-name-taken
  setup: {files: {navigation_mf.png: "the user's picture"}}
  args: [plot, mf, "builtin:navigation"]
  expect: [navigation_mf.png, exists]

- name: plot-surface-onto-the-users-png
  setup: {files: {s.png: "mine"}}
  args: [plot, surface, "builtin:navigation", --x, theta_fault, --y, delta_theta, --output, steering,
         --set, d_boundary=1, --set, theta_boundary=0, --set, steering_prev=0, --set, give_way=0, -o, s.png]
  expect: [s.png, exists]

- name: plot-surfaces-into-a-folder-of-the-users-pngs
  setup: {files: {surf/navigation_1_steering.png: "mine"}}
  args: [plot, surfaces, "builtin:navigation", -o, surf]
  expect: [surf/navigation_1_steering.png, exists]

- name: simulate-into-a-folder-with-the-users-metrics
  setup: {files: {run/metrics.json: "{\"mine\": true}"}}
  args: [simulate, "builtin:static_obstacle", -q, --out, run]
  expect: [run/metrics.json, exists]

- name: simulate-gif-onto-the-users-animation
  setup: {files: {run/run.gif: "GIF89a mine"}}
  args: [simulate, "builtin:static_obstacle", -q, --gif, --out, run]
  expect: [run/run.gif, exists]

- name: reproduce-into-a-previous-report
  setup: {files: {rp/nav-a/metrics.json: "{}", rp/report.md: "my notes"}}
  args: [reproduce, nav-a, --sweep, "0", -q, -o, rp]
  expect: [rp/nav-a/metrics.json, rp/report.md, exists]

- name: sweep-into-a-previous-sweep
  setup: {files: {sw/sweep.csv: "mine"}}
  args: [sweep, nav-d, --n, "2", -q, -o, sw]
  expect: [sw/sweep.csv, exists]

- name: evaluate-onto-the-users-report
  setup:
    copy: {worlds/a.yaml: scenarios/examples/static_obstacle.yaml}
    files: {ev/report.md: "mine"}
  args: [evaluate, worlds, -q, -o, ev]
  expect: [ev/report.md, exists]

- name: worlds-generate-onto-the-users-manifest
  setup: {files: {w/manifest.json: "{}"}}
  args: [worlds, generate, --family, static, --n, "1", --seed, "1000", -q, -o, w]
  expect: [w/manifest.json, exists]

- name: export-onto-the-users-file
  setup: {files: {u.fll: "mine"}}
  args: [export, "builtin:urgency", --to, fll, -o, u.fll]
  expect: [u.fll, exists]

- name: import-default-name-taken
  setup:
    copy: {fan.fis: tests/data/interop/fan_speed.fis}
    files: {fan.yaml: "mine"}
  args: [import, fan.fis]
  expect: [fan.yaml, exists]

- name: codegen-onto-the-users-source
  setup: {files: {gen/navigation.c: "int main(void) { return 0; }"}}
  args: [codegen, "builtin:navigation", --to, c, -o, gen]
  expect: [gen/navigation.c, exists]

- name: schema-onto-the-users-file
  setup: {files: {world.json: "{}"}}
  args: [schema, world, -o, world.json]
  expect: [world.json, exists]

- name: init-into-a-folder-with-the-users-rule-file
  setup: {files: {my/navigation.yaml: "mine"}}
  args: [init, my]
  expect: [my/, navigation.yaml, --force]

# -- outputs: never through a symlink, never onto the input ------------------------------
- name: plot-mf-through-a-symlink-with-force
  setup: {links: {nav_mf.png: "{outside}/precious.txt"}}
  args: [plot, mf, "builtin:navigation", -o, nav_mf.png, --force]
  expect: [nav_mf.png, symbolic link]

- name: export-onto-a-dangling-symlink
  setup: {links: {u.fll: "{outside}/created-elsewhere.fll"}}
  args: [export, "builtin:urgency", --to, fll, -o, u.fll]
  expect: [u.fll, symbolic link]

- name: simulate-panel-is-a-symlink-out-with-force
  setup: {dirs: [run], links: {run/trajectory.png: "{outside}/precious.txt"}}
  args: [simulate, "builtin:static_obstacle", -q, --force, --out, run]
  expect: [run/trajectory.png, symbolic link]

- name: reproduce-scenario-folder-is-a-symlink-out
  setup: {dirs: [rp], links: {rp/nav-a: "{outside}"}}
  args: [reproduce, nav-a, --sweep, "0", -q, --force, -o, rp]
  expect: [rp/nav-a, symbolic link]

- name: evaluate-gallery-is-a-symlink-out
  setup:
    copy: {worlds/a.yaml: scenarios/examples/static_obstacle.yaml}
    dirs: [ev]
    links: {ev/gallery: "{outside}"}
  args: [evaluate, worlds, -q, --force, -o, ev]
  expect: [ev/gallery, symbolic link]

- name: import-force-onto-a-hard-link-of-its-input
  setup:
    copy: {fan.fis: tests/data/interop/fan_speed.fis}
    hardlinks: {other.yaml: fan.fis}
  args: [import, fan.fis, -o, other.yaml, --force]
  expect: [other.yaml, input file]

- name: export-force-onto-a-hard-link-of-its-input
  setup:
    copy: {nav.yaml: rulebases/navigation.yaml}
    hardlinks: {nav.fll: nav.yaml}
  args: [export, nav.yaml, --to, fll, -o, nav.fll, --force]
  expect: [nav.fll, input file]

- name: codegen-force-onto-its-input
  setup: {copy: {gen/navigation.c: rulebases/navigation.yaml}}
  args: [codegen, gen/navigation.c, --to, c, -o, gen, --force, --prefix, navigation]
  expect: [gen/navigation.c, input file]

- name: init-force-onto-the-scenario-it-copies
  setup: {copy: {my/static_obstacle.yaml: scenarios/examples/static_obstacle.yaml}}
  args: [init, my, --scenario, my/static_obstacle.yaml, --force]
  expect: [my/static_obstacle.yaml, input file]

- name: plot-mf-force-onto-a-named-pipe
  setup: {fifos: [pipe.png]}
  args: [plot, mf, "builtin:navigation", -o, pipe.png, --force]
  expect: [pipe.png, not a regular file]

# -- outputs: OS errors are one line naming the path -----------------------------------
- name: plot-mf-missing-parent
  args: [plot, mf, "builtin:navigation", -o, no/such/folder/nav.png]
  expect: [no/such/folder/nav.png, does not exist]

- name: plot-mf-parent-is-a-file
  setup: {files: {notes.txt: "mine"}}
  args: [plot, mf, "builtin:navigation", -o, notes.txt/nav.png]
  expect: [notes.txt, not a folder]

- name: simulate-out-names-an-existing-file
  setup: {files: {notes.txt: "mine"}}
  args: [simulate, "builtin:static_obstacle", -q, --out, notes.txt]
  expect: [notes.txt, exists and is not a folder]

- name: plot-surfaces-out-is-a-dangling-symlink
  setup: {links: {surf: "{outside}/no-such-folder"}}
  args: [plot, surfaces, "builtin:navigation", -o, surf]
  expect: [surf, dangling symbolic link]

- name: plot-mf-full-disk
  limits: {fsize: 4096}
  args: [plot, mf, "builtin:navigation", -o, nav.png]
  expect: [nav.png, "cannot write (File too large)"]

- name: simulate-full-disk
  limits: {fsize: 1024}
  args: [simulate, "builtin:static_obstacle", -q, --set, sim.time_limit_s=1.0, --out, run]
  expect: [run/metrics.json, cannot write]
  changes: [run]      # the folder is made before the first file fails; nothing is left in it

- name: export-unwritable-folder
  setup: {dirs: [ro], readonly: [ro]}
  args: [export, "builtin:urgency", --to, fll, -o, ro/u.fll]
  expect: [ro/u.fll, Permission denied]

# -- builtin: names stay inside the package ----------------------------------------------
- name: builtin-climbs-out
  args: [eval, "builtin:../../etc/passwd", --set, x=1]
  expect: ["builtin:../../etc/passwd", not a built-in name]

- name: builtin-absolute-path
  args: [simulate, "builtin:/etc/passwd", -q]
  expect: ["builtin:/etc/passwd", not a built-in name]

- name: builtin-control-character
  args: [validate, "builtin:navigation\u0001"]
  expect: ["builtin:navigation\\x01", not a built-in name]

- name: builtin-climbs-out-from-a-world-file
  setup:
    copy: {w.yaml: scenarios/examples/static_obstacle.yaml}
    replace: {w.yaml: [["hierarchy: builtin:diagnostic_robot", "hierarchy: builtin:../../../etc/passwd"]]}
  args: [validate, w.yaml]
  expect: ["w.yaml:38:", not a built-in name]

# -- limits of a run -------------------------------------------------------------------
- name: world-time-limit-a-billion-seconds
  setup:
    copy: {w.yaml: scenarios/examples/static_obstacle.yaml}
    replace: {w.yaml: [["time_limit_s: 120", "time_limit_s: 1.0e+9"]]}
  args: [simulate, w.yaml, -q, -o, run]
  expect: ["w.yaml:42:", time_limit_s, "3600 s"]

- name: world-step-a-billion-seconds
  setup:
    copy: {w.yaml: scenarios/examples/static_obstacle.yaml}
    replace: {w.yaml: [["step_s: 0.05", "step_s: 1.0e+9"]]}
  args: [simulate, w.yaml, -q, -o, run]
  expect: ["w.yaml:41:", step_s, "1 s"]

- name: world-step-nan
  setup:
    copy: {w.yaml: scenarios/examples/static_obstacle.yaml}
    replace: {w.yaml: [["step_s: 0.05", "step_s: .nan"]]}
  args: [validate, w.yaml]
  expect: ["w.yaml:41:", step_s, finite]

- name: world-time-limit-negative
  setup:
    copy: {w.yaml: scenarios/examples/static_obstacle.yaml}
    replace: {w.yaml: [["time_limit_s: 120", "time_limit_s: -120"]]}
  args: [validate, w.yaml]
  expect: ["w.yaml:42:", time_limit_s, greater than 0]

- name: set-time-limit-a-billion-seconds
  args: [simulate, "builtin:static_obstacle", -q, -o, run, --set, sim.time_limit_s=1e9]
  expect: ["--set sim.time_limit_s=1e9", "3600 s"]

- name: set-step-too-many-steps
  args: [simulate, "builtin:static_obstacle", -q, -o, run, --set, sim.step_s=1e-5]
  expect: ["--set sim.step_s=1e-5", "100,000 steps"]

- name: set-time-limit-infinite
  args: [reproduce, nav-a, --sweep, "0", -q, -o, rp, --set, sim.time_limit_s=.inf]
  expect: ["--set sim.time_limit_s=.inf", finite]

# -- --set values -------------------------------------------------------------------------
- name: set-value-nested-deep
  args: [simulate, "builtin:static_obstacle", -q, -o, run, --set, "robot.start.x={deep}"]
  expect: ["--set robot.start.x=[[[", ":1:65:", nested more than 64 levels deep]   # the file limits (fuzzyspec.source.check_limits) run first

- name: set-value-alias-bomb
  args: [simulate, "builtin:static_obstacle", -q, -o, run, --set,
         "robot.start.x={a: &a [1, 1, 1, 1, 1, 1, 1, 1], b: &b [*a, *a, *a, *a, *a, *a, *a, *a], c: [*b, *b, *b, *b, *b, *b, *b, *b]}"]
  expect: ["--set robot.start.x=", aliases]

- name: set-value-too-long
  args: [simulate, "builtin:static_obstacle", -q, -o, run, --set, "robot.start.x={long}"]
  expect: ["--set robot.start.x=", "at most 10,000"]

- name: set-value-python-tag
  args: [simulate, "builtin:static_obstacle", -q, -o, run, --set, "robot.start.x=!!python/name:os.system"]
  expect: ["--set robot.start.x=!!python/name:os.system", tags are not part of the language]

# -- inputs that are no regular file ---------------------------------------------------
- name: import-from-a-named-pipe
  setup: {fifos: [pipe.fis]}
  args: [import, pipe.fis, -o, out.yaml]
  expect: [pipe.fis, not a regular file]

- name: plot-surfaces-two-rule-files-of-one-name
  setup:
    copy: {a/navigation.yaml: rulebases/navigation.yaml, b/navigation.yaml: rulebases/navigation.yaml}
  args: [plot, surfaces, a/navigation.yaml, b/navigation.yaml, -o, surf]
  expect: [surf/navigation_1_steering.png, two outputs]

- name: plot-mf-file-name-too-long
  args: [plot, mf, "builtin:navigation", -o, "{longname}.png"]
  expect: [File name too long]

- name: world-named-dot-dot
  setup:
    copy: {w.yaml: scenarios/examples/static_obstacle.yaml}
    replace: {w.yaml: [["name: static_obstacle", "name: .."]]}
  args: [simulate, w.yaml, -q]
  expect: ["w.yaml:2:", cannot name a scenario]

- name: simulate-force-onto-its-own-scenario
  setup: {copy: {run/metrics.json: scenarios/examples/static_obstacle.yaml}}
  args: [simulate, run/metrics.json, -q, --force, --out, run]
  expect: [run/metrics.json, input file]
