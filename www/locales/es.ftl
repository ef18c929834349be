### bslip: las palabras de la página en español.
### Review-status: wanted — written by bslip's developers, not yet reviewed by a native speaker.
### Ids and placeables as in en.ftl (docs/translating.md).

## La página (index.html)

page-title = bslip — modelo bípedo de resorte y masa: marcha y carrera
page-description = Modelo interactivo bípedo de resorte y masa de la marcha y la carrera (Geyer, Seyfarth & Blickhan 2006)
page-skip = Saltar a la animación
page-abbr = bslip
    .title = péndulo invertido bípedo con resortes
page-subtitle = modelo bípedo de resorte y masa: marcha y carrera
page-noscript = Este laboratorio necesita JavaScript y WebAssembly.
page-footer-rich = Modelo: H. Geyer, A. Seyfarth, R. Blickhan (2006) <i>Compliant leg behaviour explains basic dynamics of walking and running</i>, Proc. R. Soc. B 273:2861–2867. m = { $mass } kg, l<sub>0</sub> = { $leg } m, g = { $gravity } m/s².
lang-menu = Idioma
    .aria-label = Idioma de la página

## Ajustes predefinidos y herramientas

presets-label = Ajustes
    .aria-label = Ajustes predefinidos
preset-run = Carrera
preset-title = α0 { $alpha }°, k { $k } kN/m, Es { $energy } J: { $description }
preset-description-a = marcha simétrica, fuerza vertical en forma de M
preset-description-b = marcha asimétrica, primer pico de fuerza más alto
preset-description-c = marcha plana, poca oscilación vertical
preset-description-running = carrera de resorte y masa a unos 5 m/s
tool-share = Compartir
    .title = Copiar un enlace a este estado
tool-embed = Insertar
    .title = Copiar un fragmento iframe para la página de un curso
tool-csv = CSV
    .title = Descargar los datos representados como CSV
tool-png = PNG
    .title = Descargar la escena y los gráficos como PNG
tool-projector = Proyector
    .title = Colores de alto contraste para proyector

## Avisos, compartir, ayuda

notice-dismiss = Cerrar
    .aria-label = Cerrar los avisos
share-label = Enlace
share-close = Cerrar
share-link-label = Enlace a este estado
share-embed-label = Código para insertar
share-iframe-title = bslip: modelo bípedo de resorte y masa
help-panel =
    .aria-label = Ayuda
help-heading = Cómo se usa
help-keys-rich = <kbd>Espacio</kbd> reproducir / pausar, <kbd>N</kbd> siguiente evento, <kbd>A</kbd> siguiente ápice, <kbd>R</kbd> reiniciar, <kbd>P</kbd> empujón, <kbd>?</kbd> esta ayuda.
help-sliders-rich = Los deslizadores se mueven con las flechas (<kbd>Mayús</kbd> para pasos mayores en las casillas numéricas).
help-restart = Cambiar un parámetro reinicia el caminante desde el nuevo punto fijo estable, si lo hay, o desde la altura de ápice elegida.
help-model = El modelo: una masa puntual sobre dos piernas elásticas lineales sin masa (Geyer, Seyfarth & Blickhan 2006). La pierna en balanceo se mantiene en el ángulo de ataque α0 y aterriza cuando el cuerpo baja a l0 sin α0; la pierna de apoyo despega cuando vuelve a su longitud en reposo.

## La lección

lesson-panel =
    .aria-label = Lección
lesson-try-label = Prueba:
lesson-question-label = Pregunta:
lesson-scenes =
    .aria-label = Escenas
lesson-back = Atrás
lesson-next = Siguiente
lesson-keys-rich = <kbd>RePág</kbd> / <kbd>AvPág</kbd>
lesson-count = escena { $scene } de { $scenes }
lesson-failed-title = Lección { $name }
lesson-not-loaded = no cargada
lesson-cannot-show = Esta lección no se puede mostrar
lesson-ignored-scene = escena ignorada: se esperaba 1–{ $scenes }

## Parámetros y reproducción

controls-panel =
    .aria-label = Parámetros y reproducción
controls-heading = Parámetros
param-alpha = Ángulo de ataque
param-alpha-number =
    .aria-label = Ángulo de ataque en grados
param-k = Rigidez de la pierna
param-k-number =
    .aria-label = Rigidez de la pierna en kilonewtons por metro
param-energy = Energía del sistema
param-energy-number =
    .aria-label = Energía del sistema en julios
unit-deg = grados
start-legend = Empezar desde
start-fp = punto fijo estable
start-apex = altura de ápice
start-apex-y = Altura de ápice
start-apex-y-number =
    .aria-label = Altura de ápice en metros
gait-label = Marcha
gait-walking = caminar
gait-running = correr
playback =
    .aria-label = Reproducción
play-play = Reproducir
play-pause = Pausa
step-event = Siguiente evento
step-apex = Siguiente ápice
reset = Reiniciar
push = Empujón
    .title = Elevar el siguiente ápice la altura del empujón y ver si la marcha se recupera o falla
push-size = Altura del empujón
    .aria-label = Altura del empujón
push-option = { $mm } mm
speed-label = Velocidad
speed-option = { $speed }×

## Indicadores

readouts-panel =
    .aria-label = Marcha y estabilidad
readout-gait = Marcha
readout-phase = Fase
readout-speed = Velocidad
readout-step-length = Longitud del paso
readout-fixed-point = Punto fijo
readout-eigenvalues = Valores propios
readout-stability = Estabilidad
readout-in-words = En palabras
readout-waiting = esperando el punto fijo…
readout-no-start = sin inicio válido
readout-speed-value = { $speed } m/s
readout-length-value = { $length } m
readout-searching = buscando…
readout-invalid-params = parámetros no válidos
readout-fp-walking = Δx* = { $dx } m, y* = { $y } m
readout-fp-running = y* = { $y } m
eigen-complex = { $re }{"\u00A0"}{ $sign }{"\u00A0"}{ $im }i
eigen-separator = {"; "}
readout-eigenvalues-value = { $list }   (|{"\u2060"}λ|{"\u2060"}max{"\u00A0"}={"\u00A0"}{ $max })
readout-stable = estable
readout-unstable = inestable
readout-no-periodic-gait = ninguna marcha periódica
readout-no-fixed-point = { $gait ->
    [walking] ningún punto fijo de marcha
   *[running] ningún punto fijo de carrera
}
readout-gait-kind = { $stable ->
    [yes] marcha periódica estable (el estado estacionario)
   *[no] marcha periódica inestable (no es un estado estacionario: las perturbaciones crecen)
}
readout-gait-summary = { $kind }: { $speed } m/s, paso { $step } m, { $peaks ->
    [one] { $peaks } pico de fuerza
   *[other] { $peaks } picos de fuerza
}, { $symmetric ->
    [yes] simétrica
   *[no] asimétrica
}, recuperación { $recovery } %
readout-fixed-points-count = · { $count } puntos fijos de { $gait ->
    [walking] marcha
   *[running] carrera
} en total
readout-started-from-apex = Iniciado desde la altura de ápice: { $reason }.
readout-found-from-start = Hallada por Newton desde la marcha de los parámetros anteriores: la búsqueda desde { $seeds } semillas no halla aquí ninguna marcha estable (su cuenca no contiene ninguna de ellas).
reason-no-stable-fixed-point = { $gait ->
    [walking] aquí no hay punto fijo estable de marcha
   *[running] aquí no hay punto fijo estable de carrera
}

## La marcha en curso, fases, fallos

status-starting = empezando
status-walking = caminando ({ $steps ->
    [one] { $steps } paso
   *[other] { $steps } pasos
})
status-running = corriendo ({ $steps ->
    [one] { $steps } paso
   *[other] { $steps } pasos
})
status-failed = { $failure ->
    [fell] se cayó
    [took_off] despegó
    [turned_back] retrocedió
    [leading_leg_lifted] tropezó
    [double_support] aterrizó con las dos piernas
   *[other] se detuvo
} tras { $steps ->
    [one] { $steps } paso
   *[other] { $steps } pasos
}: { $reason }
phase = { $phase ->
    [flight] vuelo
    [single] apoyo simple
   *[double] apoyo doble
}
failure-turned-back = retrocedió en t = { $time } s
failure-took-off = despegó en apoyo simple en t = { $time } s
failure-fell = se cayó en t = { $time } s (altura del centro de masa { $y } m)
failure-leading-leg-lifted = la pierna delantera se levantó primero en t = { $time } s
failure-double-support = la segunda pierna tocó el suelo en un paso de carrera en t = { $time } s
failure-no-apex = ningún ápice en { $limit } s
failure-non-finite = la integración falló: el estado dejó de ser finito en t = { $time } s
failure-step-too-small = la integración falló: paso demasiado pequeño en t = { $time } s
failure-work-limit = límite de cálculo alcanzado en t = { $time } s
failure-ended = la simulación ha terminado
apex-not-finite = el estado de ápice no es un número finito
apex-below-ground = el ápice y = { $y } m no está por encima del suelo
apex-leg-too-long = la pierna de apoyo mediría { $length } m, más que su longitud en reposo l0 = { $l0 } m
apex-below-touchdown = el ápice y = { $y } m está por debajo de la altura de contacto y_TD = l0 sin α0 = { $ytd } m (la pierna en balanceo estaría en el suelo)
apex-energy-too-low = Es = { $energy } J es menor que los { $needed } J de energía potencial y elástica en ese ápice
failure-kind = { $kind ->
    [fell] se cae
    [took_off] despega
    [turned_back] retrocede
    [leading_leg_lifted] la pierna delantera se levanta primero
    [double_support] aterriza con las dos piernas
    [no_apex] sin ápice
    [invalid_apex] no es un estado de ápice
   *[numerical] fallo numérico
}

## La estabilidad en palabras

stability-vanishes = { $motion ->
    [turns] una perturbación desaparece en un paso y gira { $turn }° por paso
    [flips] una perturbación desaparece en un paso y cambia de lado en cada paso
   *[none] una perturbación desaparece en un paso
}
stability-shrinks = { $motion ->
    [turns] una perturbación se reduce a la mitad en { $steps } pasos y gira { $turn }° por paso
    [flips] una perturbación se reduce a la mitad en { $steps } pasos y cambia de lado en cada paso
   *[none] una perturbación se reduce a la mitad en { $steps } pasos
}
stability-grows = { $motion ->
    [turns] inestable: un error de 1 mm crece ×{ $factor } por paso y gira { $turn }° por paso
    [flips] inestable: un error de 1 mm crece ×{ $factor } por paso y cambia de lado en cada paso
   *[none] inestable: un error de 1 mm crece ×{ $factor } por paso
}
stability-neutral = { $motion ->
    [turns] neutra: una perturbación ni crece ni disminuye y gira { $turn }° por paso
    [flips] neutra: una perturbación ni crece ni disminuye y cambia de lado en cada paso
   *[none] neutra: una perturbación ni crece ni disminuye
}

## Avisos y anuncios

notice-earlier-hidden = ({ $count ->
    [one] { $count } aviso anterior no mostrado
   *[other] { $count } avisos anteriores no mostrados
})
notice-no-workers = Web Workers no disponibles: se calcula en el hilo principal
notice-from-disk = abierto desde el disco: { $notice }
notice-fixed-worker-replaced = el worker de puntos fijos falló ({ $reason }): otro worker ocupa su lugar y se le pregunta de nuevo
notice-fixed-worker-main-thread = { $again ->
    [yes] el worker de puntos fijos volvió a fallar ({ $reason }): los puntos fijos se calculan en el hilo principal (la animación puede detenerse un momento)
   *[no] el worker de puntos fijos falló ({ $reason }): los puntos fijos se calculan en el hilo principal (la animación puede detenerse un momento)
}
notice-map-worker-failed = el worker { $worker } del mapa falló ({ $reason }): { $outcome }
map-outcome-replaced = otro worker ocupa su lugar
map-outcome-none-left = el mapa no se puede calcular
map-outcome-going-on = { $workers ->
    [one] el mapa sigue con { $workers } worker
   *[other] el mapa sigue con { $workers } workers
}
map-outcome-stopped = el mapa se detuvo: { $cells } celdas desde α0, k = { $alpha }°, { $k } kN/m fallaron dos veces, cada vez con su worker
worker-reason-not-started = no arrancó en { $seconds } s
worker-reason-no-answer = no respondió en { $seconds } s
worker-reason-silent = dejó de responder
worker-reason-could-not-load = no se pudo cargar
notice-cannot-start = no se puede empezar: { $reason }
notice-simulation-stopped = simulación detenida: { $reason }
notice-push-not-applied = empujón no aplicado: { $reason }
notice-not-a-number = { $key } ignorado: no es un número (permitido { $allowed })
notice-outside = { $name } = { $value } está fuera de { $allowed }: se usa { $using }
notice-box-not-a-number = { $name }: no es un número (permitido { $allowed }); se mantiene { $kept }
quantity-apex-height = altura de ápice
range = { $from }–{ $to } { $unit }
range-whole = números enteros 1–{ $max }
notice-speed-not-offered = speed = { $value } no se ofrece ({ $offered }): se usa { $using }×
notice-expected-flag = { $key } ignorado: se esperaba 1 o 0
notice-basin-not-whole = basin_n = { $value } ignorado: no es un número entero (permitido { $allowed })
notice-basin-outside = basin_n = { $value } está fuera de 1–{ $max }: se usa { $using }
notice-value-too-long = { $key } ignorado: valor demasiado largo
notice-ignored-preset = preset ignorado: se esperaba { $names }
notice-ignored-layout = layout ignorado: se esperaba present o default
notice-ignored-theme = { $key } ignorado: se esperaba projector o default
notice-ignored-start = start ignorado: se esperaba fp o apex
notice-ignored-gait = gait ignorado: se esperaba walking o running
notice-ignored-panel = panels ignorado: un nombre desconocido (permitidos { $names })
notice-ignored-section = section ignorado: se esperaban cuatro números dx_from,dx_to,y_from,y_to (m), from < to, y > 0
notice-ignored-vary = vary ignorado: se esperaba alpha, k o energy
notice-ignored-branch = branch ignorado: se esperaba y o lambda
notice-ignored-lang = lang ignorado: se esperaba { $languages }
notice-embed-ignored-param = params.{ $key } ignorado: se esperaba uno de { $allowed }
notice-embed-param-type = params.{ $key } ignorado: se esperaba un número o un texto corto
notice-embed-push-outside = altura del empujón = { $value } está fuera de { $allowed }: se usa { $using }
list-separator = {", "}
list-or = { $first } o { $last }
announce-preset = ajuste { $name }
announce-nothing-to-play = sin inicio válido: nada que reproducir
announce-push-next = empujón de { $mm } mm en el siguiente ápice
announce-pushed = empujado: ápice { $mm } mm
announce-moved = movido a α0 { $alpha }°, k { $k } kN/m
announce-started-apex = iniciado desde el ápice Δx = { $dx } m, y = { $y } m

## Escena, inserción

stage-panel =
    .aria-label = Animación
stage-canvas =
    .aria-label = La masa puntual camina sobre dos piernas elásticas
stage-searching = Buscando el punto fijo…
stage-no-start = Sin inicio válido: elija otra altura de ápice u otra energía.
stage-caption-searching = buscando el punto fijo…
stage-clock = t = { $time } s
stage-ground-mark = { $metres } m
fullscreen = Pantalla completa
    .title = Mostrar bslip en toda la pantalla
fullscreen-exit = Salir de pantalla completa
embed-focus-hint = Las teclas controlan bslip · Esc vuelve a la página

## Gráficos en vivo, patrón de apoyo

plots-panel =
    .aria-label = Gráficos en vivo
plots-canvas =
    .aria-label = En vivo: fuerzas de reacción del suelo, desplazamiento vertical y energías
plots-canvas-present =
    .aria-label = En vivo: fuerzas de reacción del suelo de la pierna izquierda y derecha y su suma
plot-time-axis = tiempo [s]
plot-grf-axis = FRS [PC]
plot-fy-left = Fy izquierda
plot-fy-right = Fy derecha
plot-fy-sum = Fy suma
plot-fx-dashed = Fx a trazos
plot-dy-axis = Δy [m]
plot-dy-legend = Δy = y − l0 sin α0
plot-energy-axis = ΔE [J]
pattern-panel =
    .aria-label = Patrón de apoyo en estado estacionario
pattern-canvas =
    .aria-label = Patrón de la fase de apoyo del punto fijo actual, como en la figura 3 del artículo
pattern-title-searching = Patrón de apoyo en estado estacionario: buscando…
pattern-title = Apoyo en el punto fijo estable ({ $time } s)
pattern-title-none = { $gait ->
    [walking] Ningún punto fijo estable de marcha: no hay estado estacionario
   *[running] Ningún punto fijo estable de carrera: no hay estado estacionario
}
pattern-axis-time = tiempo desde el contacto (s)
pattern-axis-stance = apoyo (%)
pattern-axis-grf = FRS (PC)
pattern-axis-dy = Δy (m)
pattern-axis-energy = ΔE (J)
pattern-pendulum = péndulo invertido
pattern-pendulum-short = péndulo

## El mapa α0 × k

map-panel =
    .aria-label = Mapa de parámetros
map-canvas =
    .aria-label = Mapa de las marchas según el ángulo de ataque y la rigidez a la energía actual
map-hint = Pase el ratón sobre el mapa para ver una celda; haga clic (o Enter) para mover ahí los deslizadores.
map-cell = α0 = { $alpha }°, k = { $k } kN/m: { $what }
map-cell-not-computed = aún no calculada
map-cell-filled = { $class } (como las celdas calculadas de alrededor)
map-cell-computed = { $shown ->
    [both] { $class }, |λ|max = { $lambda }, v = { $speed } m/s
    [lambda] { $class }, |λ|max = { $lambda }
    [speed] { $class }, v = { $speed } m/s
   *[none] { $class }
}
map-axis-alpha = α0 [grados]
map-axis-k = k [kN/m]
map-tick-alpha = { $alpha }°
map-progress-refining = Es = { $energy } J · refinando las fronteras… { $cells } celdas
map-progress-coarse = Es = { $energy } J · malla gruesa… { $cells } celdas
map-progress-idle = Es = { $energy } J
map-no-stable-gait = aquí no hay marcha estable
map-no-workers = necesita Web Workers, y este navegador no inició ninguno
map-workers-failed = los workers del mapa fallaron (vea el aviso)
map-stopped = detenido: algunas celdas fallaron dos veces (vea el aviso)
map-cell-on-curve = { $cell } · sobre una frontera: { $curve }
map-curve = { $kind ->
    [fold] pliegue: un autovalor alcanza +1, dos marchas se encuentran y desaparecen
    [period_doubling] duplicación de periodo: un autovalor pasa por −1
    [neimark_sacker] Neimark–Sacker: un par complejo de autovalores cruza el círculo unidad
    [pitchfork] punto de bifurcación: la marcha simétrica y la asimétrica intercambian su estabilidad
   *[branch_end] fin de una marcha: un paso deja de existir
}
map-curve-short = { $kind ->
    [fold] pliegue (λ = +1)
    [period_doubling] duplicación de periodo (λ = −1)
    [neimark_sacker] Neimark–Sacker (|λ| = 1)
    [pitchfork] punto de bifurcación
   *[branch_end] fin de una marcha
}
map-progress-curves = Es = { $energy } J · trazando las curvas frontera… { $cells } celdas
map-progress-complete = Es = { $energy } J · completo en { $seconds } s ({ $curves ->
    [one] { $curves } curva frontera
   *[other] { $curves } curvas frontera
}, { $cells } celdas calculadas)
class-none = ninguna marcha estable
class-walking = marcha, { $peaks ->
    [one] { $peaks } pico
   *[other] { $peaks } picos
}, { $symmetric ->
    [yes] simétrica
   *[no] asimétrica
}
class-walking-or-more = marcha, { $peaks }+ picos, { $symmetric ->
    [yes] simétrica
   *[no] asimétrica
}
class-running = carrera
class-walking-and-running = marcha y carrera

## El mapa de retorno

returnmap-panel =
    .aria-label = Mapa de retorno
returnmap-tools =
    .aria-label = Vista del mapa de retorno
returnmap-title = Mapa de retorno
returnmap-zoom-in = Acercar
    .title = Acercar alrededor del cursor o del punto fijo estable (+)
returnmap-zoom-out = Alejar
    .title = Alejar (−)
returnmap-whole = Sección entera
    .title = Toda la región donde existen estados de ápice
returnmap-steps = N
    .title = El máximo de pasos por celda de la cuenca
returnmap-ghost = Fantasma
    .title = Un segundo caminante tenue sobre la órbita propia del punto fijo estable
returnmap-csv = Cuenca CSV
    .title = Descargar la malla de la cuenca como CSV
returnmap-png = PNG
    .title = Descargar el mapa de retorno como PNG
returnmap-canvas =
    .aria-label = Mapa de retorno de ápices: los ápices en vivo, los puntos fijos con sus direcciones propias y la cuenca de atracción; haga clic para iniciar el caminante en un estado de ápice, flechas y Enter con el teclado
returnmap-legend =
    .aria-label = Leyenda de la cuenca
returnmap-points =
    .aria-label = Puntos fijos en palabras
returnmap-hint = Haga clic en un punto de la sección (o use las flechas y Enter) para iniciar ahí el caminante.
returnmap-info = { $progress }. { $cursor }
returnmap-progress-checked = cuenca en N = { $steps } pasos: { $columns } × { $rows } celdas, todas calculadas (resolución completa tras { $full } s, todas las celdas tras { $all } s)
returnmap-progress-checking = cuenca en N = { $steps } pasos: { $columns } × { $rows } celdas, { $computed } calculadas ({ $full } s); comprobando el resto, dentro de bloques cuyas esquinas coinciden{ $held ->
    [yes] {", "}cuando termine el mapa
   *[no] {""}
}…
returnmap-progress-computing = cuenca en N = { $steps } pasos: calculando, { $computed } de { $cells } celdas, espaciado { $spacing }…
returnmap-progress-waiting = cuenca en N = { $steps } pasos: esperando al mapa α0 × k, cuyo panel está a la vista; { $computed } de { $cells } celdas por ahora…
returnmap-cursor-walking = Δx = { $dx } m, y = { $y } m: { $what }
returnmap-cursor-running = y = { $y } m: { $what }
returnmap-not-computed = no calculada
returnmap-arrives = llega a { $target } en { $steps ->
    [one] { $steps } paso
   *[other] { $steps } pasos
}
returnmap-fails-at = { $failure } en el paso { $step }
returnmap-wanders = sigue vagando tras N pasos
returnmap-attractor = atractor { $number }
returnmap-fixed-point = #{ $number }
returnmap-legend-arrives = llega a { $target } (0 … { $steps } pasos)
returnmap-legend-fails = falla: { $failure }
returnmap-legend-wanders = sigue vagando tras { $steps } pasos
returnmap-point = #{ $number } { $stable ->
    [yes] estable
   *[no] inestable
} en { $at }, |λ|max = { $lambda }: { $words }
returnmap-marker = #{ $number } |λ|max { $lambda }
returnmap-no-basin = sin cuenca
returnmap-no-basin-reason = sin cuenca: { $reason }
returnmap-needs-workers = la cuenca necesita los Web Workers del mapa, y no hay ninguno en marcha
returnmap-stopped = la cuenca se detuvo: un lote de { $cells } celdas falló dos veces, cada vez con su worker
returnmap-axis-dx = Δx = x_COM − x_pie en el ápice (m)
returnmap-axis-y = altura de ápice y (m)
returnmap-axis-yi = altura de ápice y_i (m)
returnmap-axis-next = siguiente ápice y_i+1 (m)

## The branches panel (issue 19)

branches-panel =
    .aria-label = Ramas
branches-tools =
    .aria-label = Vista de ramas
branches-title = Ramas
branches-show = Mostrar
branches-axis =
    .title = Qué muestra la rama frente al último control deslizante movido
branches-axis-y = altura del ápice y*
branches-axis-lambda = |λ|max
branches-canvas =
    .aria-label = Los puntos fijos de la marcha actual mientras el parámetro del último control movido recorre su rango: estables en trazo continuo, inestables en discontinuo, cada cambio marcado; un clic mueve el control allí
branches-changes =
    .aria-label = Los cambios de la rama en palabras
branches-plot-title = { $gait ->
    [walking] marcha al variar { $param }
   *[running] carrera al variar { $param }
}
branches-no-change = Ningún cambio a lo largo de esta rama en el rango del control.
branches-none = Sin rama: { $reason }
branches-none-here = Aquí no hay rama (ver abajo)
branches-mark-neimark-sacker = NS
branches-mark-period-doubling = PD
branches-mark-fold = pliegue
branches-mark-pitchfork = BP
branches-mark-end = fin
branches-following = Siguiendo la rama…
notice-branches-worker-replaced = el worker de las ramas falló ({ $reason }): un nuevo worker ocupa su lugar y se le pregunta de nuevo
notice-branches-worker-main-thread = { $again ->
    [yes] el worker de las ramas volvió a fallar ({ $reason }): las ramas se calculan en el hilo principal (la animación puede detenerse un momento)
   *[no] el worker de las ramas falló ({ $reason }): las ramas se calculan en el hilo principal (la animación puede detenerse un momento)
}
notice-locale-failed = { $file }: { $reason } (la página sigue en { $language })

## A branch's changes (studies::continuation, bslip::words::change)

change-at = { $param ->
    [alpha] α0 = { $value }°
    [k] k = { $value } kN/m
   *[energy] Es = { $value } J
}
change-side = { $side ->
    [below] por debajo
   *[above] por encima
}
change-gait = { $gait ->
    [walking-two] marcha de período dos
    [running-two] carrera de período dos
    [walking] marcha
   *[running] carrera
}
change-ns = { $stability ->
    [loses] en { $at } el par complejo de autovalores sale del círculo unidad: { $side }, una perturbación ya no se extingue sino que gira alrededor del punto fijo en una espiral creciente de { $turn }° por paso
    [gains] en { $at } el par complejo de autovalores entra en el círculo unidad: { $side }, una perturbación vuelve en espiral al punto fijo, { $turn }° por paso
   *[other] en { $at } el par complejo de autovalores cruza el círculo unidad, girando { $turn }° por paso
}
change-pd = { $stability ->
    [loses] en { $at } un autovalor pasa por −1: se ramifica una marcha de período dos, que alterna dos pasos distintos; { $side }, una perturbación cambia de lado en cada paso y crece, y la { $gait } pierde su estabilidad
    [gains] en { $at } un autovalor pasa por −1: se ramifica una marcha de período dos, que alterna dos pasos distintos; { $side }, una perturbación cambia de lado en cada paso y se extingue: la { $gait } es estable
   *[other] en { $at } un autovalor pasa por −1: se ramifica una marcha de período dos, que alterna dos pasos distintos; la { $gait } es inestable a ambos lados
}
change-fold = { $stable ->
    [yes] en { $at } esta { $gait } se encuentra con una inestable y ambas desaparecen (un autovalor llega a +1): { $side } de { $at } no existe tal marcha
   *[no] en { $at } esta { $gait } se encuentra con otra y ambas desaparecen (un autovalor llega a +1): { $side } de { $at } no existe tal marcha
}
change-pitchfork = { $stability ->
    [loses] en { $at } { $which } y las dos intercambian la estabilidad (un autovalor pasa por +1): { $side }, esta marcha es inestable y la otra toma su estabilidad
    [gains] en { $at } { $which } y las dos intercambian la estabilidad (un autovalor pasa por +1): { $side }, esta marcha es la estable
   *[other] en { $at } { $which } y las dos intercambian la estabilidad (un autovalor pasa por +1): aquí ninguna es estable
}
change-pitchfork-which = { $symmetric ->
    [yes] la marcha simétrica se encuentra con una rama de marchas asimétricas
   *[no] esta marcha asimétrica cruza la simétrica
}
change-end = en { $at } termina la { $gait }: { $why }
change-end-took-off = el doble apoyo se reduce a nada: más allá, la pierna de apoyo despega antes de que la otra aterrice
change-end-leading-leg = más allá, la pierna delantera despegaría antes que la trasera en el doble apoyo
change-end-fell = más allá, el modelo cae: la pierna oscilante vuelve a aterrizar, o el siguiente ápice queda por debajo de la altura de contacto
change-end-turned-back = más allá, la velocidad de avance cae a cero y el modelo retrocede
change-end-double-support = más allá, la segunda pierna toca el suelo durante el apoyo
change-end-no-apex = más allá, el paso no alcanza ningún ápice
change-end-leg-too-long = la pierna de apoyo alcanza su longitud de reposo en el ápice: más allá, el ápice necesitaría una pierna más larga que l0
change-end-below-touchdown = el ápice baja a la altura de contacto l0 sin α0: más allá, la pierna oscilante estaría dentro del suelo
change-end-energy-too-low = la velocidad de avance en el ápice cae a cero
change-end-not-computable = más allá, el paso no se puede calcular
change-end-not-smooth = la secuencia de eventos del paso cambia ahí (p. ej., aparece un nuevo ápice) y la rama no se puede seguir más allá
change-end-params = los parámetros salen de su rango permitido
