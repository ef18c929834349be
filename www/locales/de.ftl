### bslip: die Wörter der Seite auf Deutsch.
### Review-status: wanted — written by bslip's developers, not yet reviewed by a native speaker.
### Ids and placeables as in en.ftl (docs/translating.md).

## Die Seite (index.html)

page-title = bslip — zweibeiniges Feder-Masse-Modell: Gehen und Laufen
page-description = Interaktives zweibeiniges Feder-Masse-Modell des Gehens und Laufens (Geyer, Seyfarth & Blickhan 2006)
page-skip = Zur Animation springen
page-abbr = bslip
    .title = zweibeiniges federbelastetes inverses Pendel
page-subtitle = zweibeiniges Feder-Masse-Modell: Gehen & Laufen
page-noscript = Dieses Labor braucht JavaScript und WebAssembly.
page-footer-rich = Modell: H. Geyer, A. Seyfarth, R. Blickhan (2006) <i>Compliant leg behaviour explains basic dynamics of walking and running</i>, Proc. R. Soc. B 273:2861–2867. m = { $mass } kg, l<sub>0</sub> = { $leg } m, g = { $gravity } m/s².
lang-menu = Sprache
    .aria-label = Sprache der Seite

## Voreinstellungen und Werkzeuge (Kopfzeile)

presets-label = Voreinstellungen
    .aria-label = Voreinstellungen
preset-run = Laufen
preset-title = α0 { $alpha }°, k { $k } kN/m, Es { $energy } J: { $description }
preset-description-a = symmetrisches Gehen, M-förmige Vertikalkraft
preset-description-b = asymmetrisches Gehen, erstes Kraftmaximum höher
preset-description-c = flaches Gehen, kleine vertikale Auslenkung
preset-description-running = Feder-Masse-Laufen mit etwa 5 m/s
tool-share = Teilen
    .title = Einen Link auf diesen Zustand kopieren
tool-embed = Einbetten
    .title = Einen iframe-Ausschnitt für eine Kursseite kopieren
tool-csv = CSV
    .title = Die dargestellten Daten als CSV herunterladen
tool-png = PNG
    .title = Bühne und Diagramme als PNG herunterladen
tool-projector = Beamer
    .title = Kontrastreiche Farben für den Beamer

## Hinweisleiste, Teilen, Hilfe

notice-dismiss = Schließen
    .aria-label = Die Hinweise schließen
share-label = Link
share-close = Schließen
share-link-label = Link auf diesen Zustand
share-embed-label = Einbettungscode
share-iframe-title = bslip: zweibeiniges Feder-Masse-Modell
help-panel =
    .aria-label = Hilfe
help-heading = Bedienung
help-keys-rich = <kbd>Leertaste</kbd> Start / Pause, <kbd>N</kbd> nächstes Ereignis, <kbd>A</kbd> nächster Scheitelpunkt, <kbd>R</kbd> zurücksetzen, <kbd>P</kbd> Stoß, <kbd>?</kbd> diese Hilfe.
help-sliders-rich = Die Schieberegler bewegen sich mit den Pfeiltasten (<kbd>Umschalt</kbd> für größere Schritte in den Zahlenfeldern).
help-restart = Eine Änderung eines Parameters startet den Geher neu vom neuen stabilen Fixpunkt, falls es einen gibt, sonst von der gewählten Scheitelhöhe.
help-model = Das Modell: eine Punktmasse auf zwei masselosen linearen Federbeinen (Geyer, Seyfarth & Blickhan 2006). Ein Schwungbein wird im Anstellwinkel α0 gehalten und setzt auf, wenn der Körper auf l0 sin α0 gefallen ist; ein Standbein hebt ab, wenn es wieder seine Ruhelänge hat.

## Die Lektion (index.html und www/bslip-lesson.js)

lesson-panel =
    .aria-label = Lektion
lesson-try-label = Ausprobieren:
lesson-question-label = Frage:
lesson-scenes =
    .aria-label = Szenen
lesson-back = Zurück
lesson-next = Weiter
lesson-keys-rich = <kbd>Bild↑</kbd> / <kbd>Bild↓</kbd>
lesson-count = Szene { $scene } von { $scenes }
lesson-failed-title = Lektion { $name }
lesson-not-loaded = nicht geladen
lesson-cannot-show = Diese Lektion kann nicht gezeigt werden
lesson-ignored-scene = Szene ignoriert: erwartet 1–{ $scenes }

## Parameter und Wiedergabe

controls-panel =
    .aria-label = Parameter und Wiedergabe
controls-heading = Parameter
param-alpha = Anstellwinkel
param-alpha-number =
    .aria-label = Anstellwinkel in Grad
param-k = Beinsteifigkeit
param-k-number =
    .aria-label = Beinsteifigkeit in Kilonewton pro Meter
param-energy = Systemenergie
param-energy-number =
    .aria-label = Systemenergie in Joule
unit-deg = Grad
start-legend = Start von
start-fp = stabilem Fixpunkt
start-apex = Scheitelhöhe
start-apex-y = Scheitelhöhe
start-apex-y-number =
    .aria-label = Scheitelhöhe in Metern
gait-label = Gangart
gait-walking = Gehen
gait-running = Laufen
playback =
    .aria-label = Wiedergabe
play-play = Start
play-pause = Pause
step-event = Nächstes Ereignis
step-apex = Nächster Scheitel
reset = Zurücksetzen
push = Stoß
    .title = Den nächsten Scheitelpunkt um die Stoßhöhe anheben und zusehen, ob sich der Gang erholt oder scheitert
push-size = Stoßhöhe
    .aria-label = Stoßhöhe
push-option = { $mm } mm
speed-label = Tempo
speed-option = { $speed }×

## Anzeigen

readouts-panel =
    .aria-label = Gangart und Stabilität
readout-gait = Gangart
readout-phase = Phase
readout-speed = Geschwindigkeit
readout-step-length = Schrittlänge
readout-fixed-point = Fixpunkt
readout-eigenvalues = Eigenwerte
readout-stability = Stabilität
readout-in-words = In Worten
readout-waiting = warte auf den Fixpunkt…
readout-no-start = kein gültiger Start
readout-speed-value = { $speed } m/s
readout-length-value = { $length } m
readout-searching = suche…
readout-invalid-params = ungültige Parameter
readout-fp-walking = Δx* = { $dx } m, y* = { $y } m
readout-fp-running = y* = { $y } m
eigen-complex = { $re }{"\u00A0"}{ $sign }{"\u00A0"}{ $im }i
eigen-separator = {"; "}
readout-eigenvalues-value = { $list }   (|{"\u2060"}λ|{"\u2060"}max{"\u00A0"}={"\u00A0"}{ $max })
readout-stable = stabil
readout-unstable = instabil
readout-no-periodic-gait = kein periodischer Gang
readout-no-fixed-point = { $gait ->
    [walking] kein Fixpunkt des Gehens
   *[running] kein Fixpunkt des Laufens
}
readout-gait-kind = { $stable ->
    [yes] stabiler periodischer Gang (der stationäre Zustand)
   *[no] instabiler periodischer Gang (kein stationärer Zustand: Störungen wachsen)
}
readout-gait-summary = { $kind }: { $speed } m/s, Schritt { $step } m, { $peaks ->
    [one] { $peaks } Kraftmaximum
   *[other] { $peaks } Kraftmaxima
}, { $symmetric ->
    [yes] symmetrisch
   *[no] asymmetrisch
}, Rückgewinnung { $recovery } %
readout-fixed-points-count = · insgesamt { $count } Fixpunkte des { $gait ->
    [walking] Gehens
   *[running] Laufens
}
readout-started-from-apex = Von der Scheitelhöhe gestartet: { $reason }.
readout-found-from-start = Mit Newton vom Gang der vorigen Parameter aus gefunden: Die Suche von { $seeds } Startwerten aus findet hier keinen stabilen Gang (sein Einzugsgebiet enthält keinen davon).
reason-no-stable-fixed-point = { $gait ->
    [walking] hier kein stabiler Fixpunkt des Gehens
   *[running] hier kein stabiler Fixpunkt des Laufens
}

## Der Gang im Verlauf, Phasen, Fehlschläge

status-starting = startet
status-walking = geht ({ $steps ->
    [one] { $steps } Schritt
   *[other] { $steps } Schritte
})
status-running = läuft ({ $steps ->
    [one] { $steps } Schritt
   *[other] { $steps } Schritte
})
status-failed = { $failure ->
    [fell] gestürzt
    [took_off] abgehoben
    [turned_back] umgekehrt
    [leading_leg_lifted] gestolpert
    [double_support] auf beiden Beinen gelandet
   *[other] angehalten
} nach { $steps ->
    [one] { $steps } Schritt
   *[other] { $steps } Schritten
}: { $reason }
phase = { $phase ->
    [flight] Flugphase
    [single] Einbeinstand
   *[double] Doppelstand
}
failure-turned-back = bei t = { $time } s rückwärts umgekehrt
failure-took-off = bei t = { $time } s im Einbeinstand abgehoben
failure-fell = bei t = { $time } s gestürzt (Schwerpunkthöhe { $y } m)
failure-leading-leg-lifted = bei t = { $time } s hob das vordere Bein zuerst ab
failure-double-support = bei t = { $time } s setzte in einem Laufschritt das zweite Bein auf
failure-no-apex = kein Scheitelpunkt innerhalb von { $limit } s
failure-non-finite = Integration fehlgeschlagen: der Zustand wurde bei t = { $time } s unendlich
failure-step-too-small = Integration fehlgeschlagen: Schrittweite bei t = { $time } s zu klein
failure-work-limit = Rechengrenze bei t = { $time } s erreicht
failure-ended = die Simulation ist beendet
apex-not-finite = der Scheitelzustand ist keine endliche Zahl
apex-below-ground = der Scheitel y = { $y } m liegt nicht über dem Boden
apex-leg-too-long = das Standbein wäre { $length } m lang, länger als seine Ruhelänge l0 = { $l0 } m
apex-below-touchdown = der Scheitel y = { $y } m liegt unter der Aufsetzhöhe y_TD = l0 sin α0 = { $ytd } m (das Schwungbein wäre im Boden)
apex-energy-too-low = Es = { $energy } J liegt unter den { $needed } J Lage- und Federenergie an diesem Scheitel
failure-kind = { $kind ->
    [fell] stürzt
    [took_off] hebt ab
    [turned_back] kehrt um
    [leading_leg_lifted] vorderes Bein hebt zuerst ab
    [double_support] landet auf beiden Beinen
    [no_apex] kein Scheitel
    [invalid_apex] kein Scheitelzustand
   *[numerical] numerischer Fehler
}

## Stabilität in Worten

stability-vanishes = { $motion ->
    [turns] eine Störung verschwindet in einem Schritt und dreht sich um { $turn }° pro Schritt
    [flips] eine Störung verschwindet in einem Schritt und wechselt mit jedem Schritt die Seite
   *[none] eine Störung verschwindet in einem Schritt
}
stability-shrinks = { $motion ->
    [turns] eine Störung halbiert sich in { $steps } Schritten und dreht sich um { $turn }° pro Schritt
    [flips] eine Störung halbiert sich in { $steps } Schritten und wechselt mit jedem Schritt die Seite
   *[none] eine Störung halbiert sich in { $steps } Schritten
}
stability-grows = { $motion ->
    [turns] instabil: ein Fehler von 1 mm wächst pro Schritt um ×{ $factor } und dreht sich um { $turn }° pro Schritt
    [flips] instabil: ein Fehler von 1 mm wächst pro Schritt um ×{ $factor } und wechselt mit jedem Schritt die Seite
   *[none] instabil: ein Fehler von 1 mm wächst pro Schritt um ×{ $factor }
}
stability-neutral = { $motion ->
    [turns] neutral: eine Störung wächst und schrumpft nicht und dreht sich um { $turn }° pro Schritt
    [flips] neutral: eine Störung wächst und schrumpft nicht und wechselt mit jedem Schritt die Seite
   *[none] neutral: eine Störung wächst und schrumpft nicht
}

## Hinweise und Ansagen

notice-earlier-hidden = ({ $count ->
    [one] { $count } früherer Hinweis nicht gezeigt
   *[other] { $count } frühere Hinweise nicht gezeigt
})
notice-no-workers = Keine Web Worker verfügbar: es wird im Hauptthread gerechnet
notice-from-disk = von der Festplatte geöffnet: { $notice }
notice-fixed-worker-replaced = der Fixpunkt-Worker ist ausgefallen ({ $reason }): ein neuer Worker tritt an seine Stelle und wird erneut gefragt
notice-fixed-worker-main-thread = { $again ->
    [yes] der Fixpunkt-Worker ist erneut ausgefallen ({ $reason }): die Fixpunkte werden im Hauptthread berechnet (die Animation kann kurz stocken)
   *[no] der Fixpunkt-Worker ist ausgefallen ({ $reason }): die Fixpunkte werden im Hauptthread berechnet (die Animation kann kurz stocken)
}
notice-map-worker-failed = Karten-Worker { $worker } ist ausgefallen ({ $reason }): { $outcome }
map-outcome-replaced = ein neuer Worker tritt an seine Stelle
map-outcome-none-left = die Karte kann nicht berechnet werden
map-outcome-going-on = { $workers ->
    [one] die Karte wird mit { $workers } Worker fortgesetzt
   *[other] die Karte wird mit { $workers } Workern fortgesetzt
}
map-outcome-stopped = die Karte wurde angehalten: { $cells } Zellen ab α0, k = { $alpha }°, { $k } kN/m sind zweimal gescheitert, jedes Mal mit ihrem Worker
worker-reason-not-started = er ist nicht innerhalb von { $seconds } s gestartet
worker-reason-no-answer = er hat nicht innerhalb von { $seconds } s geantwortet
worker-reason-silent = er antwortet nicht mehr
worker-reason-could-not-load = er konnte nicht geladen werden
notice-cannot-start = Start nicht möglich: { $reason }
notice-simulation-stopped = Simulation angehalten: { $reason }
notice-push-not-applied = Stoß nicht ausgeführt: { $reason }
notice-not-a-number = { $key } ignoriert: keine Zahl (erlaubt { $allowed })
notice-outside = { $name } = { $value } liegt außerhalb von { $allowed }: verwende { $using }
notice-box-not-a-number = { $name }: keine Zahl (erlaubt { $allowed }); { $kept } beibehalten
quantity-apex-height = Scheitelhöhe
range = { $from }–{ $to } { $unit }
range-whole = ganze Zahlen 1–{ $max }
notice-speed-not-offered = speed = { $value } wird nicht angeboten ({ $offered }): verwende { $using }×
notice-expected-flag = { $key } ignoriert: erwartet 1 oder 0
notice-basin-not-whole = basin_n = { $value } ignoriert: keine ganze Zahl (erlaubt { $allowed })
notice-basin-outside = basin_n = { $value } liegt außerhalb von 1–{ $max }: verwende { $using }
notice-value-too-long = { $key } ignoriert: Wert zu lang
notice-ignored-preset = preset ignoriert: erwartet { $names }
notice-ignored-layout = layout ignoriert: erwartet present oder default
notice-ignored-theme = { $key } ignoriert: erwartet projector oder default
notice-ignored-start = start ignoriert: erwartet fp oder apex
notice-ignored-gait = gait ignoriert: erwartet walking oder running
notice-ignored-panel = panels ignoriert: ein unbekannter Name (erlaubt { $names })
notice-ignored-section = section ignoriert: erwartet vier Zahlen dx_from,dx_to,y_from,y_to (m), from < to, y > 0
notice-ignored-vary = vary ignoriert: erwartet alpha, k oder energy
notice-ignored-branch = branch ignoriert: erwartet y oder lambda
notice-ignored-lang = lang ignoriert: erwartet { $languages }
notice-embed-ignored-param = params.{ $key } ignoriert: erwartet eines von { $allowed }
notice-embed-param-type = params.{ $key } ignoriert: erwartet eine Zahl oder eine kurze Zeichenkette
notice-embed-push-outside = Stoßhöhe = { $value } liegt außerhalb von { $allowed }: verwende { $using }
list-separator = {", "}
list-or = { $first } oder { $last }
announce-preset = Voreinstellung { $name }
announce-nothing-to-play = kein gültiger Start: nichts abzuspielen
announce-push-next = Stoß von { $mm } mm am nächsten Scheitel
announce-pushed = gestoßen: Scheitel { $mm } mm
announce-moved = gewechselt zu α0 { $alpha }°, k { $k } kN/m
announce-started-apex = gestartet vom Scheitel Δx = { $dx } m, y = { $y } m

## Bühne, Einbettung

stage-panel =
    .aria-label = Animation
stage-canvas =
    .aria-label = Die Punktmasse geht auf zwei Federbeinen
stage-searching = Suche den Fixpunkt…
stage-no-start = Kein gültiger Start: eine andere Scheitelhöhe oder Energie wählen.
stage-caption-searching = suche den Fixpunkt…
stage-clock = t = { $time } s
stage-ground-mark = { $metres } m
fullscreen = Vollbild
    .title = bslip auf dem ganzen Bildschirm zeigen
fullscreen-exit = Vollbild beenden
embed-focus-hint = Die Tasten steuern bslip · Esc kehrt zur Seite zurück

## Diagramme, Standphasenmuster

plots-panel =
    .aria-label = Live-Diagramme
plots-canvas =
    .aria-label = Live: Bodenreaktionskräfte, vertikale Verschiebung und Energien
plots-canvas-present =
    .aria-label = Live: Bodenreaktionskräfte des linken und rechten Beins und ihre Summe
plot-time-axis = Zeit [s]
plot-grf-axis = BRK [KG]
plot-fy-left = Fy links
plot-fy-right = Fy rechts
plot-fy-sum = Fy Summe
plot-fx-dashed = Fx gestrichelt
plot-dy-axis = Δy [m]
plot-dy-legend = Δy = y − l0 sin α0
plot-energy-axis = ΔE [J]
pattern-panel =
    .aria-label = Standphasenmuster im stationären Zustand
pattern-canvas =
    .aria-label = Standphasenmuster des aktuellen Fixpunkts, wie in Abbildung 3 des Artikels
pattern-title-searching = Standphasenmuster im stationären Zustand: suche…
pattern-title = Standphase am stabilen Fixpunkt ({ $time } s)
pattern-title-none = { $gait ->
    [walking] Kein stabiler Fixpunkt des Gehens: kein stationärer Zustand
   *[running] Kein stabiler Fixpunkt des Laufens: kein stationärer Zustand
}
pattern-axis-time = Zeit seit dem Aufsetzen (s)
pattern-axis-stance = Standphase (%)
pattern-axis-grf = BRK (KG)
pattern-axis-dy = Δy (m)
pattern-axis-energy = ΔE (J)
pattern-pendulum = inverses Pendel
pattern-pendulum-short = Pendel

## Die α0 × k-Karte

map-panel =
    .aria-label = Parameterkarte
map-canvas =
    .aria-label = Karte der Gangarten über Anstellwinkel und Steifigkeit bei der aktuellen Energie
map-hint = Mit der Maus über die Karte fahren für eine Zelle; klicken (oder Enter), um die Schieberegler dorthin zu setzen.
map-cell = α0 = { $alpha }°, k = { $k } kN/m: { $what }
map-cell-not-computed = noch nicht berechnet
map-cell-filled = { $class } (wie die berechneten Zellen ringsum)
map-cell-computed = { $shown ->
    [both] { $class }, |λ|max = { $lambda }, v = { $speed } m/s
    [lambda] { $class }, |λ|max = { $lambda }
    [speed] { $class }, v = { $speed } m/s
   *[none] { $class }
}
map-axis-alpha = α0 [Grad]
map-axis-k = k [kN/m]
map-tick-alpha = { $alpha }°
map-progress-refining = Es = { $energy } J · verfeinere die Grenzen… { $cells } Zellen
map-progress-coarse = Es = { $energy } J · grobes Gitter… { $cells } Zellen
map-progress-idle = Es = { $energy } J
map-no-stable-gait = hier kein stabiler Gang
map-no-workers = braucht Web Worker, und dieser Browser hat keinen gestartet
map-workers-failed = die Worker der Karte sind ausgefallen (siehe Hinweis)
map-stopped = angehalten: einige Zellen sind zweimal gescheitert (siehe Hinweis)
map-cell-on-curve = { $cell } · auf einer Grenze: { $curve }
map-curve = { $kind ->
    [fold] Falte: ein Eigenwert erreicht +1, zwei Gangarten treffen sich und verschwinden
    [period_doubling] Periodenverdopplung: ein Eigenwert durchläuft −1
    [neimark_sacker] Neimark–Sacker: ein komplexes Eigenwertpaar kreuzt den Einheitskreis
    [pitchfork] Verzweigungspunkt: die symmetrische und die asymmetrische Gangart tauschen ihre Stabilität
   *[branch_end] Ende einer Gangart: ein Schritt existiert nicht mehr
}
map-curve-short = { $kind ->
    [fold] Falte (λ = +1)
    [period_doubling] Periodenverdopplung (λ = −1)
    [neimark_sacker] Neimark–Sacker (|λ| = 1)
    [pitchfork] Verzweigungspunkt
   *[branch_end] Ende einer Gangart
}
map-progress-curves = Es = { $energy } J · verfolge die Grenzkurven… { $cells } Zellen
map-progress-complete = Es = { $energy } J · fertig in { $seconds } s ({ $curves ->
    [one] { $curves } Grenzkurve
   *[other] { $curves } Grenzkurven
}, { $cells } Zellen berechnet)
class-none = kein stabiler Gang
class-walking = Gehen, { $peaks ->
    [one] { $peaks } Maximum
   *[other] { $peaks } Maxima
}, { $symmetric ->
    [yes] symmetrisch
   *[no] asymmetrisch
}
class-walking-or-more = Gehen, { $peaks }+ Maxima, { $symmetric ->
    [yes] symmetrisch
   *[no] asymmetrisch
}
class-running = Laufen
class-walking-and-running = Gehen und Laufen

## Die Rückkehrabbildung

returnmap-panel =
    .aria-label = Rückkehrabbildung
returnmap-tools =
    .aria-label = Ansicht der Rückkehrabbildung
returnmap-title = Rückkehrabbildung
returnmap-zoom-in = Vergrößern
    .title = Um den Cursor oder den stabilen Fixpunkt vergrößern (+)
returnmap-zoom-out = Verkleinern
    .title = Verkleinern (−)
returnmap-whole = Ganzer Schnitt
    .title = Das ganze Gebiet, in dem es Scheitelzustände gibt
returnmap-steps = N
    .title = Die meisten Schritte pro Zelle des Einzugsgebiets
returnmap-ghost = Geist
    .title = Ein blasser zweiter Geher auf der eigenen Bahn des stabilen Fixpunkts
returnmap-csv = Einzugsgebiet CSV
    .title = Das Gitter des Einzugsgebiets als CSV herunterladen
returnmap-png = PNG
    .title = Die Rückkehrabbildung als PNG herunterladen
returnmap-canvas =
    .aria-label = Scheitel-Rückkehrabbildung: die aktuellen Scheitel, die Fixpunkte mit ihren Eigenrichtungen und das Einzugsgebiet; klicken, um den Geher an einem Scheitelzustand zu starten, Pfeile und Enter über die Tastatur
returnmap-legend =
    .aria-label = Legende des Einzugsgebiets
returnmap-points =
    .aria-label = Fixpunkte in Worten
returnmap-hint = Einen Punkt des Schnitts anklicken (oder Pfeile und Enter), um den Geher dort zu starten.
returnmap-info = { $progress }. { $cursor }
returnmap-progress-checked = Einzugsgebiet innerhalb von N = { $steps } Schritten: { $columns } × { $rows } Zellen, jede berechnet (volle Auflösung nach { $full } s, alle Zellen nach { $all } s)
returnmap-progress-checking = Einzugsgebiet innerhalb von N = { $steps } Schritten: { $columns } × { $rows } Zellen, { $computed } berechnet ({ $full } s); prüfe den Rest in Blöcken mit gleichen Ecken{ $held ->
    [yes] {", "}sobald die Karte fertig ist
   *[no] {""}
}…
returnmap-progress-computing = Einzugsgebiet innerhalb von N = { $steps } Schritten: berechne, { $computed } von { $cells } Zellen, Abstand { $spacing }…
returnmap-progress-waiting = Einzugsgebiet innerhalb von N = { $steps } Schritten: wartet auf die α0-×-k-Karte, deren Feld zu sehen ist; bisher { $computed } von { $cells } Zellen…
returnmap-cursor-walking = Δx = { $dx } m, y = { $y } m: { $what }
returnmap-cursor-running = y = { $y } m: { $what }
returnmap-not-computed = nicht berechnet
returnmap-arrives = erreicht { $target } in { $steps ->
    [one] { $steps } Schritt
   *[other] { $steps } Schritten
}
returnmap-fails-at = { $failure } bei Schritt { $step }
returnmap-wanders = irrt nach N Schritten noch umher
returnmap-attractor = Attraktor { $number }
returnmap-fixed-point = #{ $number }
returnmap-legend-arrives = erreicht { $target } (0 … { $steps } Schritte)
returnmap-legend-fails = scheitert: { $failure }
returnmap-legend-wanders = irrt nach { $steps } Schritten noch umher
returnmap-point = #{ $number } { $stable ->
    [yes] stabil
   *[no] instabil
} bei { $at }, |λ|max = { $lambda }: { $words }
returnmap-marker = #{ $number } |λ|max { $lambda }
returnmap-no-basin = kein Einzugsgebiet
returnmap-no-basin-reason = kein Einzugsgebiet: { $reason }
returnmap-needs-workers = das Einzugsgebiet braucht die Web Worker der Karte, und keiner läuft
returnmap-stopped = das Einzugsgebiet wurde angehalten: ein Stapel von { $cells } Zellen ist zweimal gescheitert, jedes Mal mit seinem Worker
returnmap-axis-dx = Δx = x_COM − x_Fuß im Scheitel (m)
returnmap-axis-y = Scheitelhöhe y (m)
returnmap-axis-yi = Scheitelhöhe y_i (m)
returnmap-axis-next = nächster Scheitel y_i+1 (m)

## The branches panel (issue 19)

branches-panel =
    .aria-label = Zweige
branches-tools =
    .aria-label = Ansicht der Zweige
branches-title = Zweige
branches-show = Zeigen
branches-axis =
    .title = Was der Zweig über dem zuletzt bewegten Schieberegler zeigt
branches-axis-y = Scheitelhöhe y*
branches-axis-lambda = |λ|max
branches-canvas =
    .aria-label = Die Fixpunkte der aktuellen Gangart, während der Parameter des zuletzt bewegten Schiebereglers seinen Bereich durchläuft: stabil durchgezogen, instabil gestrichelt, jede Änderung markiert; ein Klick setzt den Regler dorthin
branches-changes =
    .aria-label = Die Änderungen des Zweigs in Worten
branches-plot-title = { $gait ->
    [walking] Gehen, während sich { $param } ändert
   *[running] Laufen, während sich { $param } ändert
}
branches-no-change = Keine Änderung entlang dieses Zweigs im Bereich des Reglers.
branches-none = Kein Zweig: { $reason }
branches-none-here = Hier kein Zweig (siehe unten)
branches-mark-neimark-sacker = NS
branches-mark-period-doubling = PD
branches-mark-fold = Falte
branches-mark-pitchfork = BP
branches-mark-end = Ende
branches-following = Der Zweig wird verfolgt …
notice-branches-worker-replaced = der Worker der Zweige ist ausgefallen ({ $reason }): ein neuer Worker übernimmt und wird erneut gefragt
notice-branches-worker-main-thread = { $again ->
    [yes] der Worker der Zweige ist erneut ausgefallen ({ $reason }): Zweige werden im Hauptthread berechnet (die Animation kann kurz stocken)
   *[no] der Worker der Zweige ist ausgefallen ({ $reason }): Zweige werden im Hauptthread berechnet (die Animation kann kurz stocken)
}
notice-locale-failed = { $file }: { $reason } (die Seite bleibt auf { $language })

## A branch's changes (studies::continuation, bslip::words::change)

change-at = { $param ->
    [alpha] α0 = { $value }°
    [k] k = { $value } kN/m
   *[energy] Es = { $value } J
}
change-side = { $side ->
    [below] unterhalb
   *[above] oberhalb
}
change-gait = { $gait ->
    [walking-two] Zweierperioden-Gehen
    [running-two] Zweierperioden-Laufen
    [walking] Gehen
   *[running] Laufen
}
change-ns = { $stability ->
    [loses] bei { $at } verlässt das komplexe Eigenwertpaar den Einheitskreis: { $side } davon klingt eine Störung nicht mehr ab, sondern umkreist den Fixpunkt in einer wachsenden Spirale von { $turn }° pro Schritt
    [gains] bei { $at } tritt das komplexe Eigenwertpaar in den Einheitskreis ein: { $side } davon kehrt eine Störung spiralförmig zum Fixpunkt zurück, { $turn }° pro Schritt
   *[other] bei { $at } kreuzt das komplexe Eigenwertpaar den Einheitskreis und dreht sich um { $turn }° pro Schritt
}
change-pd = { $stability ->
    [loses] bei { $at } passiert ein Eigenwert −1: ein Gang der Periode zwei mit zwei abwechselnden Schritten zweigt ab; { $side } davon wechselt eine Störung jeden Schritt die Seite und wächst, und das { $gait } verliert seine Stabilität
    [gains] bei { $at } passiert ein Eigenwert −1: ein Gang der Periode zwei mit zwei abwechselnden Schritten zweigt ab; { $side } davon wechselt eine Störung jeden Schritt die Seite und klingt ab: das { $gait } ist stabil
   *[other] bei { $at } passiert ein Eigenwert −1: ein Gang der Periode zwei mit zwei abwechselnden Schritten zweigt ab; das { $gait } ist auf beiden Seiten instabil
}
change-fold = { $stable ->
    [yes] bei { $at } trifft dieses { $gait } auf ein instabiles, und beide verschwinden (ein Eigenwert erreicht +1): { $side } von { $at } gibt es diesen Gang nicht
   *[no] bei { $at } trifft dieses { $gait } auf ein weiteres, und beide verschwinden (ein Eigenwert erreicht +1): { $side } von { $at } gibt es diesen Gang nicht
}
change-pitchfork = { $stability ->
    [loses] bei { $at } { $which }, und die beiden tauschen die Stabilität (ein Eigenwert passiert +1): { $side } davon ist dieser Gang instabil und der andere übernimmt seine Stabilität
    [gains] bei { $at } { $which }, und die beiden tauschen die Stabilität (ein Eigenwert passiert +1): { $side } davon ist dieser Gang der stabile
   *[other] bei { $at } { $which }, und die beiden tauschen die Stabilität (ein Eigenwert passiert +1): hier ist keiner stabil
}
change-pitchfork-which = { $symmetric ->
    [yes] trifft der symmetrische Gang auf einen Zweig asymmetrischer Gänge
   *[no] kreuzt dieser asymmetrische Gang den symmetrischen
}
change-end = bei { $at } endet das { $gait }: { $why }
change-end-took-off = die Doppelstützphase schrumpft auf null: dahinter hebt das Standbein ab, bevor das andere Bein aufsetzt
change-end-leading-leg = dahinter würde das vordere Bein vor dem hinteren aus der Doppelstützphase abheben
change-end-fell = dahinter fällt das Modell: das Schwungbein setzt erneut auf, oder der nächste Scheitel liegt unter der Aufsetzhöhe
change-end-turned-back = dahinter sinkt die Vorwärtsgeschwindigkeit auf null und das Modell kehrt um
change-end-double-support = dahinter setzt das zweite Bein während der Standphase auf
change-end-no-apex = dahinter erreicht der Schritt keinen Scheitel
change-end-leg-too-long = das Standbein erreicht am Scheitel seine Ruhelänge: dahinter bräuchte der Scheitel ein Bein länger als l0
change-end-below-touchdown = der Scheitel sinkt auf die Aufsetzhöhe l0 sin α0: dahinter wäre das Schwungbein im Boden
change-end-energy-too-low = die Vorwärtsgeschwindigkeit am Scheitel sinkt auf null
change-end-not-computable = dahinter lässt sich der Schritt nicht berechnen
change-end-not-smooth = die Abfolge der Ereignisse im Schritt ändert sich dort (z. B. erscheint ein neuer Scheitel), und der Zweig lässt sich nicht weiter verfolgen
change-end-params = die Parameter verlassen ihren erlaubten Bereich
