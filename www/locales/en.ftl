### bslip: every word the page shows, in English. Built into the page; every
### other language falls back to it. Syntax: a subset of Project Fluent
### (src/i18n/syntax.rs). Ids: area-what. Placeables are named after the
### quantities: $alpha (deg), $k (kN/m), $energy (J), $time (s), $steps …
### Numbers arrive with their digits (1 → "1", 0.97083 → "0.9708"); only the
### words around them are translated. A message whose id ends in -rich may
### contain <kbd>, <sub>, <sup>, <i>, <b>, <abbr> (no attributes).
### How to add a language: docs/translating.md.

## The page (index.html)

page-title = bslip — bipedal spring–mass walking and running
page-description = Interactive bipedal spring-mass model of walking and running (Geyer, Seyfarth & Blickhan 2006)
page-skip = Skip to the animation
page-abbr = bslip
    .title = bipedal spring-loaded inverted pendulum
page-subtitle = bipedal spring–mass walking & running
page-noscript = This lab needs JavaScript and WebAssembly.
page-footer-rich = Model: H. Geyer, A. Seyfarth, R. Blickhan (2006) <i>Compliant leg behaviour explains basic dynamics of walking and running</i>, Proc. R. Soc. B 273:2861–2867. m = { $mass } kg, l<sub>0</sub> = { $leg } m, g = { $gravity } m/s².
lang-menu = Language
    .aria-label = Language of the page

## Presets and tools (the header)

presets-label = Presets
    .aria-label = Presets
preset-run = Run
preset-title = α0 { $alpha }°, k { $k } kN/m, Es { $energy } J: { $description }
preset-description-a = symmetric walking, M-shaped vertical force
preset-description-b = asymmetric walking, first force peak higher
preset-description-c = flat walking, small vertical excursion
preset-description-running = spring-mass running at about 5 m/s
tool-share = Share
    .title = Copy a link to this state
tool-embed = Embed
    .title = Copy an iframe snippet for a course page
tool-csv = CSV
    .title = Download the plotted data as CSV
tool-png = PNG
    .title = Download the stage and plots as PNG
tool-projector = Projector
    .title = High-contrast projector colours

## Notice bar, share box, help

notice-dismiss = Dismiss
    .aria-label = Dismiss the notices
share-label = Link
share-close = Close
share-link-label = Link to this state
share-embed-label = Embed code
share-iframe-title = bslip: bipedal spring-mass model
help-panel =
    .aria-label = Help
help-heading = How to use
help-keys-rich = <kbd>Space</kbd> play / pause, <kbd>N</kbd> next event, <kbd>A</kbd> next apex, <kbd>R</kbd> reset, <kbd>P</kbd> push, <kbd>?</kbd> this help.
help-sliders-rich = Sliders move with the arrow keys (<kbd>Shift</kbd> for larger steps inside the number boxes).
help-restart = Changing a parameter restarts the walker from the new stable fixed point, if there is one, or from the chosen apex height.
help-model = The model: a point mass on two massless linear spring legs (Geyer, Seyfarth & Blickhan 2006). A swing leg is held at the angle of attack α0 and lands when the body falls to l0 sin α0; a stance leg lifts off when it is back at its rest length.

## The lesson box (index.html and www/bslip-lesson.js)

lesson-panel =
    .aria-label = Lesson
lesson-try-label = Try:
lesson-question-label = Question:
lesson-scenes =
    .aria-label = Scenes
lesson-back = Back
lesson-next = Next
lesson-keys-rich = <kbd>PageUp</kbd> / <kbd>PageDown</kbd>
lesson-count = scene { $scene } of { $scenes }
lesson-failed-title = Lesson { $name }
lesson-not-loaded = not loaded
lesson-cannot-show = This lesson cannot be shown
lesson-ignored-scene = ignored scene: expected 1–{ $scenes }

## Parameters and playback

controls-panel =
    .aria-label = Parameters and playback
controls-heading = Parameters
param-alpha = Angle of attack
param-alpha-number =
    .aria-label = Angle of attack in degrees
param-k = Leg stiffness
param-k-number =
    .aria-label = Leg stiffness in kilonewtons per metre
param-energy = System energy
param-energy-number =
    .aria-label = System energy in joules
unit-deg = deg
start-legend = Start from
start-fp = stable fixed point
start-apex = apex height
start-apex-y = Apex height
start-apex-y-number =
    .aria-label = Apex height in metres
gait-label = Gait
gait-walking = walking
gait-running = running
playback =
    .aria-label = Playback
play-play = Play
play-pause = Pause
step-event = Next event
step-apex = Next apex
reset = Reset
push = Push
    .title = Raise the next apex by the push height and watch the gait recover or fail
push-size = Push height
    .aria-label = Push height
push-option = { $mm } mm
speed-label = Speed
speed-option = { $speed }×

## Readouts

readouts-panel =
    .aria-label = Gait and stability
readout-gait = Gait
readout-phase = Phase
readout-speed = Speed
readout-step-length = Step length
readout-fixed-point = Fixed point
readout-eigenvalues = Eigenvalues
readout-stability = Stability
readout-in-words = In words
readout-waiting = waiting for the fixed point…
readout-no-start = no valid start
readout-speed-value = { $speed } m/s
readout-length-value = { $length } m
readout-searching = searching…
readout-invalid-params = invalid parameters
readout-fp-walking = Δx* = { $dx } m, y* = { $y } m
readout-fp-running = y* = { $y } m
# One eigenvalue of a complex pair; $sign is + or −. The no-break spaces keep it on one line.
eigen-complex = { $re }{"\u00A0"}{ $sign }{"\u00A0"}{ $im }i
# Between two eigenvalues (a semicolon where the decimal separator is a comma).
eigen-separator = {", "}
# The word joiners keep "(|λ|max" whole.
readout-eigenvalues-value = { $list }   (|{"\u2060"}λ|{"\u2060"}max{"\u00A0"}={"\u00A0"}{ $max })
readout-stable = stable
readout-unstable = unstable
readout-no-periodic-gait = no periodic gait
readout-no-fixed-point = { $gait ->
    [walking] no walking fixed point
   *[running] no running fixed point
}
readout-gait-kind = { $stable ->
    [yes] stable periodic gait (the steady state)
   *[no] unstable periodic gait (not a steady state: perturbations grow)
}
readout-gait-summary = { $kind }: { $speed } m/s, step { $step } m, { $peaks ->
    [one] { $peaks } GRF peak
   *[other] { $peaks } GRF peaks
}, { $symmetric ->
    [yes] symmetric
   *[no] asymmetric
}, recovery { $recovery } %
readout-fixed-points-count = · { $count } { $gait ->
    [walking] walking
   *[running] running
} fixed points in all
readout-started-from-apex = Started from the apex height: { $reason }.
readout-found-from-start = Found by Newton from the gait of the parameters before: the search from { $seeds } seeds finds no stable gait here (its basin holds none of them).
reason-no-stable-fixed-point = { $gait ->
    [walking] no stable walking fixed point here
   *[running] no stable running fixed point here
}

## The gait as it happens (src/web/run.rs), phases, failures (the model's kinds)

status-starting = starting
status-walking = walking ({ $steps } steps)
status-running = running ({ $steps } steps)
# $failure is the model's code (fell, took_off, turned_back, leading_leg_lifted, double_support, invalid_apex, no_apex, numerical).
status-failed = { $failure ->
    [fell] fell
    [took_off] took off
    [turned_back] turned back
    [leading_leg_lifted] stumbled
    [double_support] landed on both legs
   *[other] stopped
} after { $steps } steps: { $reason }
phase = { $phase ->
    [flight] flight
    [single] single support
   *[double] double support
}
failure-turned-back = turned backward at t = { $time } s
failure-took-off = took off in single support at t = { $time } s
failure-fell = fell at t = { $time } s (COM height { $y } m)
failure-leading-leg-lifted = the leading leg lifted first at t = { $time } s
failure-double-support = the second leg touched down in a running step at t = { $time } s
failure-no-apex = no apex within { $limit } s
failure-non-finite = integration failed: state became non-finite at t = { $time } s
failure-step-too-small = integration failed: step size underflow at t = { $time } s
failure-work-limit = work limit reached at t = { $time } s
failure-ended = the simulation has ended
apex-not-finite = the apex state is not a finite number
apex-below-ground = the apex y = { $y } m is not above the ground
apex-leg-too-long = the stance leg would be { $length } m long, longer than its rest length l0 = { $l0 } m
apex-below-touchdown = the apex y = { $y } m is below the touchdown height y_TD = l0 sin α0 = { $ytd } m (the swing leg would be in the ground)
apex-energy-too-low = Es = { $energy } J is below the { $needed } J of potential and spring energy at that apex
# A basin legend's words for the model's failure kinds.
failure-kind = { $kind ->
    [fell] falls
    [took_off] takes off
    [turned_back] turns back
    [leading_leg_lifted] leading leg lifts first
    [double_support] lands on both legs
    [no_apex] no apex
    [invalid_apex] not an apex state
   *[numerical] numerical failure
}

## Stability in words (model::studies::stability): what the leading
## eigenvalue does to a disturbance. $motion: turns (a complex pair, $turn
## degrees per step), flips (a negative real eigenvalue), none.

stability-vanishes = { $motion ->
    [turns] a disturbance vanishes in one step and turns { $turn }° per step
    [flips] a disturbance vanishes in one step and changes side every step
   *[none] a disturbance vanishes in one step
}
stability-shrinks = { $motion ->
    [turns] a disturbance shrinks to half in { $steps } steps and turns { $turn }° per step
    [flips] a disturbance shrinks to half in { $steps } steps and changes side every step
   *[none] a disturbance shrinks to half in { $steps } steps
}
stability-grows = { $motion ->
    [turns] unstable: a 1 mm error grows ×{ $factor } per step and turns { $turn }° per step
    [flips] unstable: a 1 mm error grows ×{ $factor } per step and changes side every step
   *[none] unstable: a 1 mm error grows ×{ $factor } per step
}
stability-neutral = { $motion ->
    [turns] neutral: a disturbance neither grows nor shrinks and turns { $turn }° per step
    [flips] neutral: a disturbance neither grows nor shrinks and changes side every step
   *[none] neutral: a disturbance neither grows nor shrinks
}

## Notices and announcements

notice-earlier-hidden = ({ $count } earlier notices not shown)
notice-no-workers = Web Workers unavailable: computing on the main thread
notice-from-disk = opened from disk, { $notice }
notice-fixed-worker-replaced = the fixed-point worker failed ({ $reason }): a new worker takes its place and is asked again
notice-fixed-worker-main-thread = { $again ->
    [yes] the fixed-point worker failed again ({ $reason }): fixed points are computed on the main thread (the animation may pause briefly)
   *[no] the fixed-point worker failed ({ $reason }): fixed points are computed on the main thread (the animation may pause briefly)
}
notice-map-worker-failed = map worker { $worker } failed ({ $reason }): { $outcome }
map-outcome-replaced = a new worker takes its place
map-outcome-none-left = the map cannot be computed
map-outcome-going-on = { $workers ->
    [one] the map goes on with { $workers } worker
   *[other] the map goes on with { $workers } workers
}
map-outcome-stopped = the map stopped: { $cells } cells from α0, k = { $alpha }°, { $k } kN/m on failed twice, each time with its worker
worker-reason-not-started = it did not start within { $seconds } s
worker-reason-no-answer = it did not answer within { $seconds } s
worker-reason-silent = it stopped answering
worker-reason-could-not-load = it could not load
notice-cannot-start = cannot start: { $reason }
notice-simulation-stopped = simulation stopped: { $reason }
notice-push-not-applied = push not applied: { $reason }
# $allowed is a range-… message.
notice-not-a-number = ignored { $key }: not a number (allowed { $allowed })
notice-outside = { $name } = { $value } is outside { $allowed }: using { $using }
notice-box-not-a-number = { $name }: not a number (allowed { $allowed }); kept { $kept }
# The number box of the apex height in the notices above ($name; the others are named by their URL keys alpha, k, energy).
quantity-apex-height = apex height
range = { $from }–{ $to } { $unit }
range-whole = whole numbers 1–{ $max }
notice-speed-not-offered = speed = { $value } is not offered ({ $offered }): using { $using }×
notice-expected-flag = ignored { $key }: expected 1 or 0
notice-basin-not-whole = ignored basin_n = { $value }: not a whole number (allowed { $allowed })
notice-basin-outside = basin_n = { $value } is outside 1–{ $max }: using { $using }
notice-value-too-long = ignored { $key }: value too long
notice-ignored-preset = ignored preset: expected { $names }
notice-ignored-layout = ignored layout: expected present or default
notice-ignored-theme = ignored { $key }: expected projector or default
notice-ignored-start = ignored start: expected fp or apex
notice-ignored-gait = ignored gait: expected walking or running
notice-ignored-panel = ignored panels: an unknown name (allowed { $names })
notice-ignored-section = ignored section: expected four numbers dx_from,dx_to,y_from,y_to (m), from < to, y > 0
notice-ignored-vary = ignored vary: expected alpha, k or energy
notice-ignored-branch = ignored branch: expected y or lambda
notice-ignored-lang = ignored lang: expected { $languages }
notice-embed-ignored-param = ignored params.{ $key }: expected one of { $allowed }
notice-embed-param-type = ignored params.{ $key }: expected a number or a short string
notice-embed-push-outside = push height = { $value } is outside { $allowed }: using { $using }
# Lists: "A, B, C or running".
list-separator = {", "}
list-or = { $first } or { $last }
announce-preset = preset { $name }
announce-nothing-to-play = no valid start: nothing to play
announce-push-next = push of { $mm } mm at the next apex
announce-pushed = pushed: apex { $mm } mm
announce-moved = moved to α0 { $alpha }°, k { $k } kN/m
announce-started-apex = started from the apex Δx = { $dx } m, y = { $y } m

## Stage, embedding

stage-panel =
    .aria-label = Animation
stage-canvas =
    .aria-label = The point mass walking on two spring legs
stage-searching = Searching for the fixed point…
stage-no-start = No valid start: choose another apex height or energy.
stage-caption-searching = searching for the fixed point…
stage-clock = t = { $time } s
stage-ground-mark = { $metres } m
fullscreen = Full screen
    .title = Show bslip on the whole screen
fullscreen-exit = Exit full screen
embed-focus-hint = Keys control bslip · Esc returns to the page

## Live plots, stance pattern

plots-panel =
    .aria-label = Live plots
plots-canvas =
    .aria-label = Live ground reaction forces, vertical displacement and energies
plots-canvas-present =
    .aria-label = Live ground reaction forces of the left and right leg and their sum
plot-time-axis = time [s]
plot-grf-axis = GRF [bw]
plot-fy-left = Fy left
plot-fy-right = Fy right
plot-fy-sum = Fy sum
plot-fx-dashed = Fx dashed
plot-dy-axis = Δy [m]
plot-dy-legend = Δy = y − l0 sin α0
plot-energy-axis = ΔE [J]
pattern-panel =
    .aria-label = Steady-state stance pattern
pattern-canvas =
    .aria-label = Stance-phase pattern of the current fixed point, as in the paper's figure 3
pattern-title-searching = Steady-state stance pattern: searching…
pattern-title = Stance at the stable fixed point ({ $time } s)
pattern-title-none = { $gait ->
    [walking] No stable walking fixed point: no steady state
   *[running] No stable running fixed point: no steady state
}
pattern-axis-time = time since touchdown (s)
pattern-axis-stance = stance (%)
pattern-axis-grf = GRF (bw)
pattern-axis-dy = Δy (m)
pattern-axis-energy = ΔE (J)
pattern-pendulum = inverted pendulum
pattern-pendulum-short = pendulum

## The α0 × k map

map-panel =
    .aria-label = Parameter map
map-canvas =
    .aria-label = Map of gaits over angle of attack and stiffness at the current energy
map-hint = Hover over the map for a cell; click (or Enter) to move the sliders there.
map-cell = α0 = { $alpha }°, k = { $k } kN/m: { $what }
map-cell-not-computed = not computed yet
map-cell-filled = { $class } (as the computed cells around it)
# $shown: both, lambda, speed or none (what the cell has).
map-cell-computed = { $shown ->
    [both] { $class }, |λ|max = { $lambda }, v = { $speed } m/s
    [lambda] { $class }, |λ|max = { $lambda }
    [speed] { $class }, v = { $speed } m/s
   *[none] { $class }
}
map-axis-alpha = α0 [deg]
map-axis-k = k [kN/m]
map-tick-alpha = { $alpha }°
map-progress-refining = Es = { $energy } J · refining the boundaries… { $cells } cells
map-progress-coarse = Es = { $energy } J · coarse grid… { $cells } cells
map-progress-idle = Es = { $energy } J
map-no-stable-gait = no stable gait here
map-no-workers = needs Web Workers, and this browser started none
map-workers-failed = the map's workers failed (see the notice)
map-stopped = stopped: some cells failed twice (see the notice)
map-cell-on-curve = { $cell } · on a boundary: { $curve }
map-curve = { $kind ->
    [fold] fold: an eigenvalue reaches +1, two gaits meet and vanish
    [period_doubling] period doubling: an eigenvalue passes −1
    [neimark_sacker] Neimark–Sacker: a complex pair of eigenvalues crosses the unit circle
    [pitchfork] branch point: the symmetric and the asymmetric gaits exchange stability
   *[branch_end] end of a gait: a step stops existing
}
map-curve-short = { $kind ->
    [fold] fold (λ = +1)
    [period_doubling] period doubling (λ = −1)
    [neimark_sacker] Neimark–Sacker (|λ| = 1)
    [pitchfork] branch point
   *[branch_end] end of a gait
}
map-progress-curves = Es = { $energy } J · tracing the boundary curves… { $cells } cells
map-progress-complete = Es = { $energy } J · complete in { $seconds } s ({ $curves ->
    [one] { $curves } boundary curve
   *[other] { $curves } boundary curves
}, { $cells } cells computed)
class-none = no stable gait
class-walking = walking, { $peaks ->
    [one] { $peaks } peak
   *[other] { $peaks } peaks
}, { $symmetric ->
    [yes] symmetric
   *[no] asymmetric
}
# The legend's last walking entry: that many peaks or more.
class-walking-or-more = walking, { $peaks }+ peaks, { $symmetric ->
    [yes] symmetric
   *[no] asymmetric
}
class-running = running
class-walking-and-running = walking and running

## The return map

returnmap-panel =
    .aria-label = Return map
returnmap-tools =
    .aria-label = Return map view
returnmap-title = Return map
returnmap-zoom-in = Zoom in
    .title = Zoom in about the cursor or the stable fixed point (+)
returnmap-zoom-out = Zoom out
    .title = Zoom out (−)
returnmap-whole = Whole section
    .title = The whole region where apex states exist
returnmap-steps = N
    .title = The basin's most steps per cell
returnmap-ghost = Ghost
    .title = A faint second walker on the stable fixed point's own orbit
returnmap-csv = Basin CSV
    .title = Download the basin grid as CSV
returnmap-png = PNG
    .title = Download the return map as PNG
returnmap-canvas =
    .aria-label = Apex return map: the live apexes, the fixed points with their eigen-directions and the basin of attraction; click to start the walker at an apex state, arrows and Enter from the keyboard
returnmap-legend =
    .aria-label = Basin legend
returnmap-points =
    .aria-label = Fixed points in words
returnmap-hint = Click a point of the section (or use the arrows and Enter) to start the walker there.
returnmap-info = { $progress }. { $cursor }
returnmap-progress-checked = basin within N = { $steps } steps: { $columns } × { $rows } cells, every one computed (full resolution after { $full } s, all cells after { $all } s)
returnmap-progress-checking = basin within N = { $steps } steps: { $columns } × { $rows } cells, { $computed } computed ({ $full } s); checking the rest, inside blocks whose corners agree{ $held ->
    [yes] {" "}once the map is done
   *[no] {""}
}…
returnmap-progress-computing = basin within N = { $steps } steps: computing, { $computed } of { $cells } cells, spacing { $spacing }…
returnmap-progress-waiting = basin within N = { $steps } steps: waiting for the α0 × k map, whose panel is in view; { $computed } of { $cells } cells so far…
returnmap-cursor-walking = Δx = { $dx } m, y = { $y } m: { $what }
returnmap-cursor-running = y = { $y } m: { $what }
returnmap-not-computed = not computed
returnmap-arrives = arrives at { $target } in { $steps } steps
returnmap-fails-at = { $failure } at step { $step }
returnmap-wanders = still wandering after N steps
returnmap-attractor = attractor { $number }
returnmap-fixed-point = #{ $number }
returnmap-legend-arrives = arrives at { $target } (0 … { $steps } steps)
returnmap-legend-fails = fails: { $failure }
returnmap-legend-wanders = still wandering after { $steps } steps
returnmap-point = #{ $number } { $stable ->
    [yes] stable
   *[no] unstable
} at { $at }, |λ|max = { $lambda }: { $words }
returnmap-marker = #{ $number } |λ|max { $lambda }
returnmap-no-basin = no basin
returnmap-no-basin-reason = no basin: { $reason }
returnmap-needs-workers = the basin needs the map's Web Workers, and none is running
returnmap-stopped = the basin stopped: a batch of { $cells } cells failed twice, each time with its worker
returnmap-axis-dx = Δx = x_COM − x_foot at apex (m)
returnmap-axis-y = apex height y (m)
returnmap-axis-yi = apex height y_i (m)
returnmap-axis-next = next apex y_i+1 (m)

## The branches panel (issue 19)

branches-panel =
    .aria-label = Branches
branches-tools =
    .aria-label = Branch view
branches-title = Branches
branches-show = Show
branches-axis =
    .title = What the branch shows against the slider last moved
branches-axis-y = apex height y*
branches-axis-lambda = |λ|max
branches-canvas =
    .aria-label = The current gait's fixed points as the parameter of the slider last moved goes over its range: stable solid, unstable dashed, each change marked; click to move the slider there
branches-changes =
    .aria-label = The branch's changes in words
branches-plot-title = { $gait ->
    [walking] walking gait as { $param } moves
   *[running] running gait as { $param } moves
}
branches-no-change = No change along this branch over the slider's range.
branches-none = No branch: { $reason }
branches-none-here = No branch here (see below)
branches-mark-neimark-sacker = NS
branches-mark-period-doubling = PD
branches-mark-fold = fold
branches-mark-pitchfork = BP
branches-mark-end = end
branches-following = Following the branch…
notice-branches-worker-replaced = the branches worker failed ({ $reason }): a new worker takes its place and is asked again
notice-branches-worker-main-thread = { $again ->
    [yes] the branches worker failed again ({ $reason }): branches are computed on the main thread (the animation may pause briefly)
   *[no] the branches worker failed ({ $reason }): branches are computed on the main thread (the animation may pause briefly)
}
notice-locale-failed = { $file }: { $reason } (the page stays in { $language })

## A branch's changes (studies::continuation, bslip::words::change)

change-at = { $param ->
    [alpha] α0 = { $value }°
    [k] k = { $value } kN/m
   *[energy] Es = { $value } J
}
change-side = { $side ->
    [below] below
   *[above] above
}
change-gait = { $gait ->
    [walking-two] period-two walking
    [running-two] period-two running
    [walking] walking
   *[running] running
}
change-ns = { $stability ->
    [loses] at { $at } the complex pair of eigenvalues leaves the unit circle: { $side } it, a disturbance no longer dies out but circles the fixed point in a growing spiral of { $turn }° per step
    [gains] at { $at } the complex pair of eigenvalues enters the unit circle: { $side } it, a disturbance spirals back into the fixed point, { $turn }° per step
   *[other] at { $at } the complex pair of eigenvalues crosses the unit circle, turning { $turn }° per step
}
change-pd = { $stability ->
    [loses] at { $at } an eigenvalue passes −1: a period-two gait, alternating two different steps, branches off; { $side } it, a disturbance changes side every step and grows, and the { $gait } gait loses its stability
    [gains] at { $at } an eigenvalue passes −1: a period-two gait, alternating two different steps, branches off; { $side } it, a disturbance changes side every step and dies out: the { $gait } gait is stable
   *[other] at { $at } an eigenvalue passes −1: a period-two gait, alternating two different steps, branches off; the { $gait } gait is unstable on both sides
}
change-fold = { $stable ->
    [yes] at { $at } this { $gait } gait meets an unstable one and both vanish (an eigenvalue reaches +1): { $side } { $at } there is no such gait
   *[no] at { $at } this { $gait } gait meets another one and both vanish (an eigenvalue reaches +1): { $side } { $at } there is no such gait
}
change-pitchfork = { $stability ->
    [loses] at { $at } { $which } and the two exchange stability (an eigenvalue passes +1): { $side } it this gait is unstable and the other takes over its stability
    [gains] at { $at } { $which } and the two exchange stability (an eigenvalue passes +1): { $side } it this gait is the stable one
   *[other] at { $at } { $which } and the two exchange stability (an eigenvalue passes +1): neither is stable here
}
change-pitchfork-which = { $symmetric ->
    [yes] the symmetric gait meets a branch of asymmetric gaits
   *[no] this asymmetric gait crosses the symmetric gait
}
change-end = at { $at } the { $gait } gait ends: { $why }
change-end-took-off = the double support shrinks to nothing: past it the stance leg takes off before the other leg lands
change-end-leading-leg = past it the leading leg would lift off before the trailing leg in double support
change-end-fell = past it the model falls: the swing leg lands again, or the next apex lies below the touchdown height
change-end-turned-back = past it the forward speed drops to zero and the model turns back
change-end-double-support = past it the second leg touches down during stance
change-end-no-apex = past it the step reaches no apex
change-end-leg-too-long = the stance leg reaches its rest length at the apex: past it the apex would need a leg longer than l0
change-end-below-touchdown = the apex sinks to the touchdown height l0 sin α0: past it the swing leg would be in the ground
change-end-energy-too-low = the forward speed at the apex drops to zero
change-end-not-computable = past it the step cannot be computed
change-end-not-smooth = the step's sequence of events changes there (e.g. a new apex appears), and the branch cannot be followed past it
change-end-params = the parameters leave their allowed range
