### bslip : les mots de la page en français.
### Review-status: wanted — written by bslip's developers, not yet reviewed by a native speaker.
### Ids and placeables as in en.ftl (docs/translating.md).

## La page (index.html)

page-title = bslip — modèle bipède ressort-masse : marche et course
page-description = Modèle interactif bipède ressort-masse de la marche et de la course (Geyer, Seyfarth & Blickhan 2006)
page-skip = Aller à l'animation
page-abbr = bslip
    .title = pendule inversé bipède à ressorts
page-subtitle = modèle bipède ressort-masse : marche & course
page-noscript = Ce laboratoire a besoin de JavaScript et de WebAssembly.
page-footer-rich = Modèle : H. Geyer, A. Seyfarth, R. Blickhan (2006) <i>Compliant leg behaviour explains basic dynamics of walking and running</i>, Proc. R. Soc. B 273:2861–2867. m = { $mass } kg, l<sub>0</sub> = { $leg } m, g = { $gravity } m/s².
lang-menu = Langue
    .aria-label = Langue de la page

## Préréglages et outils

presets-label = Préréglages
    .aria-label = Préréglages
preset-run = Course
preset-title = α0 { $alpha }°, k { $k } kN/m, Es { $energy } J : { $description }
preset-description-a = marche symétrique, force verticale en M
preset-description-b = marche asymétrique, premier pic de force plus haut
preset-description-c = marche plate, faible oscillation verticale
preset-description-running = course ressort-masse à environ 5 m/s
tool-share = Partager
    .title = Copier un lien vers cet état
tool-embed = Intégrer
    .title = Copier un extrait iframe pour la page d'un cours
tool-csv = CSV
    .title = Télécharger les données tracées en CSV
tool-png = PNG
    .title = Télécharger la scène et les graphiques en PNG
tool-projector = Projecteur
    .title = Couleurs à fort contraste pour le vidéoprojecteur

## Avis, partage, aide

notice-dismiss = Fermer
    .aria-label = Fermer les avis
share-label = Lien
share-close = Fermer
share-link-label = Lien vers cet état
share-embed-label = Code d'intégration
share-iframe-title = bslip : modèle bipède ressort-masse
help-panel =
    .aria-label = Aide
help-heading = Mode d'emploi
help-keys-rich = <kbd>Espace</kbd> lecture / pause, <kbd>N</kbd> événement suivant, <kbd>A</kbd> apex suivant, <kbd>R</kbd> réinitialiser, <kbd>P</kbd> poussée, <kbd>?</kbd> cette aide.
help-sliders-rich = Les curseurs se déplacent avec les flèches (<kbd>Maj</kbd> pour de plus grands pas dans les champs numériques).
help-restart = Changer un paramètre relance le marcheur depuis le nouveau point fixe stable, s'il y en a un, sinon depuis la hauteur d'apex choisie.
help-model = Le modèle : une masse ponctuelle sur deux jambes-ressorts linéaires sans masse (Geyer, Seyfarth & Blickhan 2006). Une jambe oscillante est tenue à l'angle d'attaque α0 et se pose quand le corps descend à l0 sin α0 ; une jambe d'appui décolle quand elle retrouve sa longueur au repos.

## La leçon

lesson-panel =
    .aria-label = Leçon
lesson-try-label = Essayer :
lesson-question-label = Question :
lesson-scenes =
    .aria-label = Scènes
lesson-back = Précédent
lesson-next = Suivant
lesson-keys-rich = <kbd>Pg préc.</kbd> / <kbd>Pg suiv.</kbd>
lesson-count = scène { $scene } sur { $scenes }
lesson-failed-title = Leçon { $name }
lesson-not-loaded = non chargée
lesson-cannot-show = Cette leçon ne peut pas être affichée
lesson-ignored-scene = scène ignorée : attendu 1–{ $scenes }

## Paramètres et lecture

controls-panel =
    .aria-label = Paramètres et lecture
controls-heading = Paramètres
param-alpha = Angle d'attaque
param-alpha-number =
    .aria-label = Angle d'attaque en degrés
param-k = Raideur de la jambe
param-k-number =
    .aria-label = Raideur de la jambe en kilonewtons par mètre
param-energy = Énergie du système
param-energy-number =
    .aria-label = Énergie du système en joules
unit-deg = degrés
start-legend = Départ depuis
start-fp = le point fixe stable
start-apex = la hauteur d'apex
start-apex-y = Hauteur d'apex
start-apex-y-number =
    .aria-label = Hauteur d'apex en mètres
gait-label = Allure
gait-walking = marche
gait-running = course
playback =
    .aria-label = Lecture
play-play = Lecture
play-pause = Pause
step-event = Événement suivant
step-apex = Apex suivant
reset = Réinitialiser
push = Poussée
    .title = Relever l'apex suivant de la hauteur de poussée et voir si l'allure se rétablit ou échoue
push-size = Hauteur de poussée
    .aria-label = Hauteur de poussée
push-option = { $mm } mm
speed-label = Vitesse
speed-option = { $speed }×

## Affichages

readouts-panel =
    .aria-label = Allure et stabilité
readout-gait = Allure
readout-phase = Phase
readout-speed = Vitesse
readout-step-length = Longueur du pas
readout-fixed-point = Point fixe
readout-eigenvalues = Valeurs propres
readout-stability = Stabilité
readout-in-words = En mots
readout-waiting = en attente du point fixe…
readout-no-start = aucun départ valable
readout-speed-value = { $speed } m/s
readout-length-value = { $length } m
readout-searching = recherche…
readout-invalid-params = paramètres non valables
readout-fp-walking = Δx* = { $dx } m, y* = { $y } m
readout-fp-running = y* = { $y } m
eigen-complex = { $re }{"\u00A0"}{ $sign }{"\u00A0"}{ $im }i
eigen-separator = {" ; "}
readout-eigenvalues-value = { $list }   (|{"\u2060"}λ|{"\u2060"}max{"\u00A0"}={"\u00A0"}{ $max })
readout-stable = stable
readout-unstable = instable
readout-no-periodic-gait = aucune allure périodique
readout-no-fixed-point = { $gait ->
    [walking] aucun point fixe de marche
   *[running] aucun point fixe de course
}
readout-gait-kind = { $stable ->
    [yes] allure périodique stable (l'état stationnaire)
   *[no] allure périodique instable (pas un état stationnaire : les perturbations croissent)
}
readout-gait-summary = { $kind } : { $speed } m/s, pas { $step } m, { $peaks ->
    [one] { $peaks } pic de force
   *[other] { $peaks } pics de force
}, { $symmetric ->
    [yes] symétrique
   *[no] asymétrique
}, récupération { $recovery } %
readout-fixed-points-count = · { $count } points fixes de { $gait ->
    [walking] marche
   *[running] course
} en tout
readout-started-from-apex = Démarré depuis la hauteur d'apex : { $reason }.
readout-found-from-start = Trouvée par Newton depuis l’allure des paramètres précédents : la recherche depuis { $seeds } graines ne trouve ici aucune allure stable (son bassin n’en contient aucune).
reason-no-stable-fixed-point = { $gait ->
    [walking] pas de point fixe stable de marche ici
   *[running] pas de point fixe stable de course ici
}

## L'allure en cours, phases, échecs

status-starting = démarrage
status-walking = marche ({ $steps ->
    [one] { $steps } pas
   *[other] { $steps } pas
})
status-running = course ({ $steps ->
    [one] { $steps } pas
   *[other] { $steps } pas
})
status-failed = { $failure ->
    [fell] tombé
    [took_off] décollé
    [turned_back] reparti en arrière
    [leading_leg_lifted] trébuché
    [double_support] posé sur les deux jambes
   *[other] arrêté
} après { $steps } pas : { $reason }
phase = { $phase ->
    [flight] vol
    [single] appui simple
   *[double] double appui
}
failure-turned-back = reparti en arrière à t = { $time } s
failure-took-off = décollé en appui simple à t = { $time } s
failure-fell = tombé à t = { $time } s (hauteur du centre de masse { $y } m)
failure-leading-leg-lifted = la jambe avant s'est levée la première à t = { $time } s
failure-double-support = la seconde jambe s'est posée pendant un pas de course à t = { $time } s
failure-no-apex = aucun apex en { $limit } s
failure-non-finite = l'intégration a échoué : l'état est devenu non fini à t = { $time } s
failure-step-too-small = l'intégration a échoué : pas trop petit à t = { $time } s
failure-work-limit = limite de calcul atteinte à t = { $time } s
failure-ended = la simulation est terminée
apex-not-finite = l'état d'apex n'est pas un nombre fini
apex-below-ground = l'apex y = { $y } m n'est pas au-dessus du sol
apex-leg-too-long = la jambe d'appui mesurerait { $length } m, plus que sa longueur au repos l0 = { $l0 } m
apex-below-touchdown = l'apex y = { $y } m est sous la hauteur de contact y_TD = l0 sin α0 = { $ytd } m (la jambe oscillante serait dans le sol)
apex-energy-too-low = Es = { $energy } J est inférieure aux { $needed } J d'énergie potentielle et élastique à cet apex
failure-kind = { $kind ->
    [fell] tombe
    [took_off] décolle
    [turned_back] repart en arrière
    [leading_leg_lifted] la jambe avant se lève la première
    [double_support] se pose sur les deux jambes
    [no_apex] aucun apex
    [invalid_apex] pas un état d'apex
   *[numerical] échec numérique
}

## La stabilité en mots

stability-vanishes = { $motion ->
    [turns] une perturbation disparaît en un pas et tourne de { $turn }° par pas
    [flips] une perturbation disparaît en un pas et change de côté à chaque pas
   *[none] une perturbation disparaît en un pas
}
stability-shrinks = { $motion ->
    [turns] une perturbation diminue de moitié en { $steps } pas et tourne de { $turn }° par pas
    [flips] une perturbation diminue de moitié en { $steps } pas et change de côté à chaque pas
   *[none] une perturbation diminue de moitié en { $steps } pas
}
stability-grows = { $motion ->
    [turns] instable : une erreur de 1 mm croît de ×{ $factor } par pas et tourne de { $turn }° par pas
    [flips] instable : une erreur de 1 mm croît de ×{ $factor } par pas et change de côté à chaque pas
   *[none] instable : une erreur de 1 mm croît de ×{ $factor } par pas
}
stability-neutral = { $motion ->
    [turns] neutre : une perturbation ne croît ni ne décroît et tourne de { $turn }° par pas
    [flips] neutre : une perturbation ne croît ni ne décroît et change de côté à chaque pas
   *[none] neutre : une perturbation ne croît ni ne décroît
}

## Avis et annonces

notice-earlier-hidden = ({ $count ->
    [one] { $count } avis antérieur non affiché
   *[other] { $count } avis antérieurs non affichés
})
notice-no-workers = Web Workers indisponibles : calcul dans le fil principal
notice-from-disk = ouvert depuis le disque : { $notice }
notice-fixed-worker-replaced = le worker des points fixes a échoué ({ $reason }) : un nouveau worker prend sa place et est interrogé à nouveau
notice-fixed-worker-main-thread = { $again ->
    [yes] le worker des points fixes a de nouveau échoué ({ $reason }) : les points fixes sont calculés dans le fil principal (l'animation peut marquer une courte pause)
   *[no] le worker des points fixes a échoué ({ $reason }) : les points fixes sont calculés dans le fil principal (l'animation peut marquer une courte pause)
}
notice-map-worker-failed = le worker { $worker } de la carte a échoué ({ $reason }) : { $outcome }
map-outcome-replaced = un nouveau worker prend sa place
map-outcome-none-left = la carte ne peut pas être calculée
map-outcome-going-on = { $workers ->
    [one] la carte continue avec { $workers } worker
   *[other] la carte continue avec { $workers } workers
}
map-outcome-stopped = la carte s'est arrêtée : { $cells } cellules à partir de α0, k = { $alpha }°, { $k } kN/m ont échoué deux fois, chaque fois avec leur worker
worker-reason-not-started = il n'a pas démarré en { $seconds } s
worker-reason-no-answer = il n'a pas répondu en { $seconds } s
worker-reason-silent = il ne répond plus
worker-reason-could-not-load = il n'a pas pu être chargé
notice-cannot-start = impossible de démarrer : { $reason }
notice-simulation-stopped = simulation arrêtée : { $reason }
notice-push-not-applied = poussée non appliquée : { $reason }
notice-not-a-number = { $key } ignoré : pas un nombre (autorisé { $allowed })
notice-outside = { $name } = { $value } est hors de { $allowed } : on utilise { $using }
notice-box-not-a-number = { $name } : pas un nombre (autorisé { $allowed }) ; { $kept } conservé
quantity-apex-height = hauteur d'apex
range = { $from }–{ $to } { $unit }
range-whole = nombres entiers 1–{ $max }
notice-speed-not-offered = speed = { $value } n'est pas proposé ({ $offered }) : on utilise { $using }×
notice-expected-flag = { $key } ignoré : 1 ou 0 attendu
notice-basin-not-whole = basin_n = { $value } ignoré : pas un nombre entier (autorisé { $allowed })
notice-basin-outside = basin_n = { $value } est hors de 1–{ $max } : on utilise { $using }
notice-value-too-long = { $key } ignoré : valeur trop longue
notice-ignored-preset = preset ignoré : attendu { $names }
notice-ignored-layout = layout ignoré : present ou default attendu
notice-ignored-theme = { $key } ignoré : projector ou default attendu
notice-ignored-start = start ignoré : fp ou apex attendu
notice-ignored-gait = gait ignoré : walking ou running attendu
notice-ignored-panel = panels ignoré : un nom inconnu (permis : { $names })
notice-ignored-section = section ignoré : quatre nombres dx_from,dx_to,y_from,y_to (m) attendus, from < to, y > 0
notice-ignored-vary = vary ignoré : alpha, k ou energy attendu
notice-ignored-branch = branch ignoré : y ou lambda attendu
notice-ignored-lang = lang ignoré : attendu { $languages }
notice-embed-ignored-param = params.{ $key } ignoré : attendu l'un de { $allowed }
notice-embed-param-type = params.{ $key } ignoré : un nombre ou un texte court attendu
notice-embed-push-outside = hauteur de poussée = { $value } est hors de { $allowed } : on utilise { $using }
list-separator = {", "}
list-or = { $first } ou { $last }
announce-preset = préréglage { $name }
announce-nothing-to-play = aucun départ valable : rien à lire
announce-push-next = poussée de { $mm } mm à l'apex suivant
announce-pushed = poussé : apex { $mm } mm
announce-moved = déplacé vers α0 { $alpha }°, k { $k } kN/m
announce-started-apex = démarré depuis l'apex Δx = { $dx } m, y = { $y } m

## Scène, intégration

stage-panel =
    .aria-label = Animation
stage-canvas =
    .aria-label = La masse ponctuelle marche sur deux jambes-ressorts
stage-searching = Recherche du point fixe…
stage-no-start = Aucun départ valable : choisissez une autre hauteur d'apex ou une autre énergie.
stage-caption-searching = recherche du point fixe…
stage-clock = t = { $time } s
stage-ground-mark = { $metres } m
fullscreen = Plein écran
    .title = Afficher bslip sur tout l'écran
fullscreen-exit = Quitter le plein écran
embed-focus-hint = Les touches pilotent bslip · Échap revient à la page

## Graphiques en direct, motif d'appui

plots-panel =
    .aria-label = Graphiques en direct
plots-canvas =
    .aria-label = En direct : forces de réaction du sol, déplacement vertical et énergies
plots-canvas-present =
    .aria-label = En direct : forces de réaction du sol des jambes gauche et droite et leur somme
plot-time-axis = temps [s]
plot-grf-axis = FRS [PC]
plot-fy-left = Fy gauche
plot-fy-right = Fy droite
plot-fy-sum = Fy somme
plot-fx-dashed = Fx en tirets
plot-dy-axis = Δy [m]
plot-dy-legend = Δy = y − l0 sin α0
plot-energy-axis = ΔE [J]
pattern-panel =
    .aria-label = Motif d'appui en régime stationnaire
pattern-canvas =
    .aria-label = Motif de la phase d'appui du point fixe actuel, comme dans la figure 3 de l'article
pattern-title-searching = Motif d'appui en régime stationnaire : recherche…
pattern-title = Appui au point fixe stable ({ $time } s)
pattern-title-none = { $gait ->
    [walking] Aucun point fixe stable de marche : pas de régime stationnaire
   *[running] Aucun point fixe stable de course : pas de régime stationnaire
}
pattern-axis-time = temps depuis le contact (s)
pattern-axis-stance = appui (%)
pattern-axis-grf = FRS (PC)
pattern-axis-dy = Δy (m)
pattern-axis-energy = ΔE (J)
pattern-pendulum = pendule inversé
pattern-pendulum-short = pendule

## La carte α0 × k

map-panel =
    .aria-label = Carte des paramètres
map-canvas =
    .aria-label = Carte des allures selon l'angle d'attaque et la raideur à l'énergie actuelle
map-hint = Survolez la carte pour une cellule ; cliquez (ou Entrée) pour y placer les curseurs.
map-cell = α0 = { $alpha }°, k = { $k } kN/m : { $what }
map-cell-not-computed = pas encore calculée
map-cell-filled = { $class } (comme les cellules calculées voisines)
map-cell-computed = { $shown ->
    [both] { $class }, |λ|max = { $lambda }, v = { $speed } m/s
    [lambda] { $class }, |λ|max = { $lambda }
    [speed] { $class }, v = { $speed } m/s
   *[none] { $class }
}
map-axis-alpha = α0 [degrés]
map-axis-k = k [kN/m]
map-tick-alpha = { $alpha }°
map-progress-refining = Es = { $energy } J · affinage des frontières… { $cells } cellules
map-progress-coarse = Es = { $energy } J · grille grossière… { $cells } cellules
map-progress-idle = Es = { $energy } J
map-no-stable-gait = aucune allure stable ici
map-no-workers = nécessite des Web Workers, et ce navigateur n'en a lancé aucun
map-workers-failed = les workers de la carte ont échoué (voir l'avis)
map-stopped = arrêtée : des cellules ont échoué deux fois (voir l'avis)
map-cell-on-curve = { $cell } · sur une frontière : { $curve }
map-curve = { $kind ->
    [fold] pli : une valeur propre atteint +1, deux allures se rencontrent et disparaissent
    [period_doubling] doublement de période : une valeur propre passe par −1
    [neimark_sacker] Neimark–Sacker : une paire complexe de valeurs propres traverse le cercle unité
    [pitchfork] point de bifurcation : l'allure symétrique et l'allure asymétrique échangent leur stabilité
   *[branch_end] fin d'une allure : un pas cesse d'exister
}
map-curve-short = { $kind ->
    [fold] pli (λ = +1)
    [period_doubling] doublement de période (λ = −1)
    [neimark_sacker] Neimark–Sacker (|λ| = 1)
    [pitchfork] point de bifurcation
   *[branch_end] fin d'une allure
}
map-progress-curves = Es = { $energy } J · tracé des courbes frontières… { $cells } cellules
map-progress-complete = Es = { $energy } J · terminée en { $seconds } s ({ $curves ->
    [one] { $curves } courbe frontière
   *[other] { $curves } courbes frontières
}, { $cells } cellules calculées)
class-none = aucune allure stable
class-walking = marche, { $peaks ->
    [one] { $peaks } pic
   *[other] { $peaks } pics
}, { $symmetric ->
    [yes] symétrique
   *[no] asymétrique
}
class-walking-or-more = marche, { $peaks }+ pics, { $symmetric ->
    [yes] symétrique
   *[no] asymétrique
}
class-running = course
class-walking-and-running = marche et course

## L'application de retour

returnmap-panel =
    .aria-label = Application de retour
returnmap-tools =
    .aria-label = Vue de l'application de retour
returnmap-title = Application de retour
returnmap-zoom-in = Zoom avant
    .title = Zoomer autour du curseur ou du point fixe stable (+)
returnmap-zoom-out = Zoom arrière
    .title = Dézoomer (−)
returnmap-whole = Section entière
    .title = Toute la région où des états d'apex existent
returnmap-steps = N
    .title = Le nombre maximal de pas par cellule du bassin
returnmap-ghost = Fantôme
    .title = Un second marcheur pâle sur l'orbite propre du point fixe stable
returnmap-csv = Bassin CSV
    .title = Télécharger la grille du bassin en CSV
returnmap-png = PNG
    .title = Télécharger l'application de retour en PNG
returnmap-canvas =
    .aria-label = Application de retour des apex : les apex en direct, les points fixes avec leurs directions propres et le bassin d'attraction ; cliquez pour lancer le marcheur à un état d'apex, flèches et Entrée au clavier
returnmap-legend =
    .aria-label = Légende du bassin
returnmap-points =
    .aria-label = Points fixes en mots
returnmap-hint = Cliquez un point de la section (ou utilisez les flèches et Entrée) pour y lancer le marcheur.
returnmap-info = { $progress }. { $cursor }
returnmap-progress-checked = bassin en N = { $steps } pas : { $columns } × { $rows } cellules, toutes calculées (pleine résolution après { $full } s, toutes les cellules après { $all } s)
returnmap-progress-checking = bassin en N = { $steps } pas : { $columns } × { $rows } cellules, { $computed } calculées ({ $full } s) ; vérification du reste, dans les blocs dont les coins concordent{ $held ->
    [yes] {", "}une fois la carte terminée
   *[no] {""}
}…
returnmap-progress-computing = bassin en N = { $steps } pas : calcul, { $computed } sur { $cells } cellules, espacement { $spacing }…
returnmap-progress-waiting = bassin en N = { $steps } pas : en attente de la carte α0 × k, dont le panneau est affiché ; { $computed } sur { $cells } cellules pour l’instant…
returnmap-cursor-walking = Δx = { $dx } m, y = { $y } m : { $what }
returnmap-cursor-running = y = { $y } m : { $what }
returnmap-not-computed = pas calculée
returnmap-arrives = atteint { $target } en { $steps } pas
returnmap-fails-at = { $failure } au pas { $step }
returnmap-wanders = erre encore après N pas
returnmap-attractor = attracteur { $number }
returnmap-fixed-point = n° { $number }
returnmap-legend-arrives = atteint { $target } (0 … { $steps } pas)
returnmap-legend-fails = échoue : { $failure }
returnmap-legend-wanders = erre encore après { $steps } pas
returnmap-point = n° { $number } { $stable ->
    [yes] stable
   *[no] instable
} en { $at }, |λ|max = { $lambda } : { $words }
returnmap-marker = n° { $number } |λ|max { $lambda }
returnmap-no-basin = pas de bassin
returnmap-no-basin-reason = pas de bassin : { $reason }
returnmap-needs-workers = le bassin a besoin des Web Workers de la carte, et aucun ne tourne
returnmap-stopped = le bassin s'est arrêté : un lot de { $cells } cellules a échoué deux fois, chaque fois avec son worker
returnmap-axis-dx = Δx = x_COM − x_pied à l'apex (m)
returnmap-axis-y = hauteur d'apex y (m)
returnmap-axis-yi = hauteur d'apex y_i (m)
returnmap-axis-next = apex suivant y_i+1 (m)

## The branches panel (issue 19)

branches-panel =
    .aria-label = Branches
branches-tools =
    .aria-label = Vue des branches
branches-title = Branches
branches-show = Afficher
branches-axis =
    .title = Ce que la branche montre en fonction du dernier curseur déplacé
branches-axis-y = hauteur d’apex y*
branches-axis-lambda = |λ|max
branches-canvas =
    .aria-label = Les points fixes de l’allure actuelle quand le paramètre du dernier curseur déplacé parcourt sa plage : stables en trait plein, instables en pointillés, chaque changement marqué ; un clic y place le curseur
branches-changes =
    .aria-label = Les changements de la branche en mots
branches-plot-title = { $gait ->
    [walking] marche quand { $param } varie
   *[running] course quand { $param } varie
}
branches-no-change = Aucun changement le long de cette branche sur la plage du curseur.
branches-none = Pas de branche : { $reason }
branches-none-here = Pas de branche ici (voir ci-dessous)
branches-mark-neimark-sacker = NS
branches-mark-period-doubling = PD
branches-mark-fold = pli
branches-mark-pitchfork = BP
branches-mark-end = fin
branches-following = Suivi de la branche…
notice-branches-worker-replaced = le worker des branches a échoué ({ $reason }) : un nouveau worker prend sa place et est interrogé à nouveau
notice-branches-worker-main-thread = { $again ->
    [yes] le worker des branches a de nouveau échoué ({ $reason }) : les branches sont calculées dans le fil principal (l’animation peut marquer une courte pause)
   *[no] le worker des branches a échoué ({ $reason }) : les branches sont calculées dans le fil principal (l’animation peut marquer une courte pause)
}
notice-locale-failed = { $file } : { $reason } (la page reste en { $language })

## A branch's changes (studies::continuation, bslip::words::change)

change-at = { $param ->
    [alpha] α0 = { $value }°
    [k] k = { $value } kN/m
   *[energy] Es = { $value } J
}
change-side = { $side ->
    [below] en dessous
   *[above] au-dessus
}
change-gait = { $gait ->
    [walking-two] marche de période deux
    [running-two] course de période deux
    [walking] marche
   *[running] course
}
change-ns = { $stability ->
    [loses] à { $at } la paire complexe de valeurs propres sort du cercle unité : { $side }, une perturbation ne s’éteint plus mais tourne autour du point fixe en une spirale croissante de { $turn }° par pas
    [gains] à { $at } la paire complexe de valeurs propres entre dans le cercle unité : { $side }, une perturbation revient en spirale vers le point fixe, { $turn }° par pas
   *[other] à { $at } la paire complexe de valeurs propres traverse le cercle unité, en tournant de { $turn }° par pas
}
change-pd = { $stability ->
    [loses] à { $at } une valeur propre passe par −1 : une allure de période deux, alternant deux pas différents, bifurque ; { $side }, une perturbation change de côté à chaque pas et croît, et la { $gait } perd sa stabilité
    [gains] à { $at } une valeur propre passe par −1 : une allure de période deux, alternant deux pas différents, bifurque ; { $side }, une perturbation change de côté à chaque pas et s’éteint : la { $gait } est stable
   *[other] à { $at } une valeur propre passe par −1 : une allure de période deux, alternant deux pas différents, bifurque ; la { $gait } est instable des deux côtés
}
change-fold = { $stable ->
    [yes] à { $at } cette { $gait } rencontre une allure instable et les deux disparaissent (une valeur propre atteint +1) : { $side } de { $at } il n’y a pas de telle allure
   *[no] à { $at } cette { $gait } rencontre une autre allure et les deux disparaissent (une valeur propre atteint +1) : { $side } de { $at } il n’y a pas de telle allure
}
change-pitchfork = { $stability ->
    [loses] à { $at } { $which } et les deux échangent leur stabilité (une valeur propre passe par +1) : { $side }, cette allure est instable et l’autre reprend sa stabilité
    [gains] à { $at } { $which } et les deux échangent leur stabilité (une valeur propre passe par +1) : { $side }, cette allure est la stable
   *[other] à { $at } { $which } et les deux échangent leur stabilité (une valeur propre passe par +1) : aucune n’est stable ici
}
change-pitchfork-which = { $symmetric ->
    [yes] l’allure symétrique rencontre une branche d’allures asymétriques
   *[no] cette allure asymétrique croise l’allure symétrique
}
change-end = à { $at } la { $gait } s’arrête : { $why }
change-end-took-off = le double appui se réduit à rien : au-delà, la jambe d’appui décolle avant que l’autre ne se pose
change-end-leading-leg = au-delà, la jambe avant décollerait avant la jambe arrière en double appui
change-end-fell = au-delà, le modèle tombe : la jambe oscillante se pose à nouveau, ou l’apex suivant est sous la hauteur de contact
change-end-turned-back = au-delà, la vitesse d’avance tombe à zéro et le modèle recule
change-end-double-support = au-delà, la seconde jambe se pose pendant l’appui
change-end-no-apex = au-delà, le pas n’atteint aucun apex
change-end-leg-too-long = la jambe d’appui atteint sa longueur de repos à l’apex : au-delà, l’apex demanderait une jambe plus longue que l0
change-end-below-touchdown = l’apex descend à la hauteur de contact l0 sin α0 : au-delà, la jambe oscillante serait dans le sol
change-end-energy-too-low = la vitesse d’avance à l’apex tombe à zéro
change-end-not-computable = au-delà, le pas ne peut pas être calculé
change-end-not-smooth = la suite des événements du pas change là (p. ex. un nouvel apex apparaît), et la branche ne peut pas être suivie au-delà
change-end-params = les paramètres sortent de leur plage autorisée
