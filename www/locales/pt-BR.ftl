### bslip: as palavras da página em português do Brasil.
### Review-status: wanted — written by bslip's developers, not yet reviewed by a native speaker.
### Ids and placeables as in en.ftl (docs/translating.md).

## A página (index.html)

page-title = bslip — modelo bípede mola-massa: caminhada e corrida
page-description = Modelo interativo bípede mola-massa da caminhada e da corrida (Geyer, Seyfarth & Blickhan 2006)
page-skip = Ir para a animação
page-abbr = bslip
    .title = pêndulo invertido bípede com molas
page-subtitle = modelo bípede mola-massa: caminhada & corrida
page-noscript = Este laboratório precisa de JavaScript e WebAssembly.
page-footer-rich = Modelo: H. Geyer, A. Seyfarth, R. Blickhan (2006) <i>Compliant leg behaviour explains basic dynamics of walking and running</i>, Proc. R. Soc. B 273:2861–2867. m = { $mass } kg, l<sub>0</sub> = { $leg } m, g = { $gravity } m/s².
lang-menu = Idioma
    .aria-label = Idioma da página

## Predefinições e ferramentas

presets-label = Predefinições
    .aria-label = Predefinições
preset-run = Corrida
preset-title = α0 { $alpha }°, k { $k } kN/m, Es { $energy } J: { $description }
preset-description-a = caminhada simétrica, força vertical em forma de M
preset-description-b = caminhada assimétrica, primeiro pico de força mais alto
preset-description-c = caminhada plana, pequena oscilação vertical
preset-description-running = corrida mola-massa a cerca de 5 m/s
tool-share = Compartilhar
    .title = Copiar um link para este estado
tool-embed = Incorporar
    .title = Copiar um trecho iframe para a página de um curso
tool-csv = CSV
    .title = Baixar os dados plotados como CSV
tool-png = PNG
    .title = Baixar o palco e os gráficos como PNG
tool-projector = Projetor
    .title = Cores de alto contraste para projetor

## Avisos, compartilhar, ajuda

notice-dismiss = Fechar
    .aria-label = Fechar os avisos
share-label = Link
share-close = Fechar
share-link-label = Link para este estado
share-embed-label = Código para incorporar
share-iframe-title = bslip: modelo bípede mola-massa
help-panel =
    .aria-label = Ajuda
help-heading = Como usar
help-keys-rich = <kbd>Espaço</kbd> reproduzir / pausar, <kbd>N</kbd> próximo evento, <kbd>A</kbd> próximo ápice, <kbd>R</kbd> reiniciar, <kbd>P</kbd> empurrão, <kbd>?</kbd> esta ajuda.
help-sliders-rich = Os controles deslizantes se movem com as setas (<kbd>Shift</kbd> para passos maiores nas caixas numéricas).
help-restart = Mudar um parâmetro reinicia o caminhante a partir do novo ponto fixo estável, se houver, ou da altura de ápice escolhida.
help-model = O modelo: uma massa pontual sobre duas pernas-mola lineares sem massa (Geyer, Seyfarth & Blickhan 2006). A perna em balanço é mantida no ângulo de ataque α0 e toca o chão quando o corpo desce a l0 sin α0; a perna de apoio sai do chão quando volta ao seu comprimento de repouso.

## A lição

lesson-panel =
    .aria-label = Lição
lesson-try-label = Experimente:
lesson-question-label = Pergunta:
lesson-scenes =
    .aria-label = Cenas
lesson-back = Voltar
lesson-next = Próxima
lesson-keys-rich = <kbd>PageUp</kbd> / <kbd>PageDown</kbd>
lesson-count = cena { $scene } de { $scenes }
lesson-failed-title = Lição { $name }
lesson-not-loaded = não carregada
lesson-cannot-show = Esta lição não pode ser mostrada
lesson-ignored-scene = cena ignorada: esperado 1–{ $scenes }

## Parâmetros e reprodução

controls-panel =
    .aria-label = Parâmetros e reprodução
controls-heading = Parâmetros
param-alpha = Ângulo de ataque
param-alpha-number =
    .aria-label = Ângulo de ataque em graus
param-k = Rigidez da perna
param-k-number =
    .aria-label = Rigidez da perna em quilonewtons por metro
param-energy = Energia do sistema
param-energy-number =
    .aria-label = Energia do sistema em joules
unit-deg = graus
start-legend = Começar do
start-fp = ponto fixo estável
start-apex = altura de ápice
start-apex-y = Altura de ápice
start-apex-y-number =
    .aria-label = Altura de ápice em metros
gait-label = Marcha
gait-walking = caminhada
gait-running = corrida
playback =
    .aria-label = Reprodução
play-play = Reproduzir
play-pause = Pausar
step-event = Próximo evento
step-apex = Próximo ápice
reset = Reiniciar
push = Empurrão
    .title = Elevar o próximo ápice pela altura do empurrão e ver se a marcha se recupera ou falha
push-size = Altura do empurrão
    .aria-label = Altura do empurrão
push-option = { $mm } mm
speed-label = Velocidade
speed-option = { $speed }×

## Indicadores

readouts-panel =
    .aria-label = Marcha e estabilidade
readout-gait = Marcha
readout-phase = Fase
readout-speed = Velocidade
readout-step-length = Comprimento do passo
readout-fixed-point = Ponto fixo
readout-eigenvalues = Autovalores
readout-stability = Estabilidade
readout-in-words = Em palavras
readout-waiting = aguardando o ponto fixo…
readout-no-start = nenhum início válido
readout-speed-value = { $speed } m/s
readout-length-value = { $length } m
readout-searching = procurando…
readout-invalid-params = parâmetros inválidos
readout-fp-walking = Δx* = { $dx } m, y* = { $y } m
readout-fp-running = y* = { $y } m
eigen-complex = { $re }{"\u00A0"}{ $sign }{"\u00A0"}{ $im }i
eigen-separator = {"; "}
readout-eigenvalues-value = { $list }   (|{"\u2060"}λ|{"\u2060"}max{"\u00A0"}={"\u00A0"}{ $max })
readout-stable = estável
readout-unstable = instável
readout-no-periodic-gait = nenhuma marcha periódica
readout-no-fixed-point = { $gait ->
    [walking] nenhum ponto fixo de caminhada
   *[running] nenhum ponto fixo de corrida
}
readout-gait-kind = { $stable ->
    [yes] marcha periódica estável (o estado estacionário)
   *[no] marcha periódica instável (não é um estado estacionário: as perturbações crescem)
}
readout-gait-summary = { $kind }: { $speed } m/s, passo { $step } m, { $peaks ->
    [one] { $peaks } pico de força
   *[other] { $peaks } picos de força
}, { $symmetric ->
    [yes] simétrica
   *[no] assimétrica
}, recuperação { $recovery } %
readout-fixed-points-count = · { $count } pontos fixos de { $gait ->
    [walking] caminhada
   *[running] corrida
} ao todo
readout-started-from-apex = Iniciado da altura de ápice: { $reason }.
readout-found-from-start = Encontrada por Newton a partir da marcha dos parâmetros anteriores: a busca a partir de { $seeds } sementes não encontra aqui nenhuma marcha estável (sua bacia não contém nenhuma delas).
reason-no-stable-fixed-point = { $gait ->
    [walking] aqui não há ponto fixo estável de caminhada
   *[running] aqui não há ponto fixo estável de corrida
}

## A marcha em curso, fases, falhas

status-starting = começando
status-walking = caminhando ({ $steps ->
    [one] { $steps } passo
   *[other] { $steps } passos
})
status-running = correndo ({ $steps ->
    [one] { $steps } passo
   *[other] { $steps } passos
})
status-failed = { $failure ->
    [fell] caiu
    [took_off] decolou
    [turned_back] voltou para trás
    [leading_leg_lifted] tropeçou
    [double_support] pousou com as duas pernas
   *[other] parou
} após { $steps ->
    [one] { $steps } passo
   *[other] { $steps } passos
}: { $reason }
phase = { $phase ->
    [flight] voo
    [single] apoio simples
   *[double] apoio duplo
}
failure-turned-back = voltou para trás em t = { $time } s
failure-took-off = decolou em apoio simples em t = { $time } s
failure-fell = caiu em t = { $time } s (altura do centro de massa { $y } m)
failure-leading-leg-lifted = a perna da frente saiu do chão primeiro em t = { $time } s
failure-double-support = a segunda perna tocou o chão num passo de corrida em t = { $time } s
failure-no-apex = nenhum ápice em { $limit } s
failure-non-finite = a integração falhou: o estado deixou de ser finito em t = { $time } s
failure-step-too-small = a integração falhou: passo pequeno demais em t = { $time } s
failure-work-limit = limite de cálculo atingido em t = { $time } s
failure-ended = a simulação terminou
apex-not-finite = o estado de ápice não é um número finito
apex-below-ground = o ápice y = { $y } m não está acima do chão
apex-leg-too-long = a perna de apoio teria { $length } m, mais que seu comprimento de repouso l0 = { $l0 } m
apex-below-touchdown = o ápice y = { $y } m está abaixo da altura de contato y_TD = l0 sin α0 = { $ytd } m (a perna em balanço estaria no chão)
apex-energy-too-low = Es = { $energy } J é menor que os { $needed } J de energia potencial e elástica nesse ápice
failure-kind = { $kind ->
    [fell] cai
    [took_off] decola
    [turned_back] volta para trás
    [leading_leg_lifted] a perna da frente sai primeiro
    [double_support] pousa com as duas pernas
    [no_apex] sem ápice
    [invalid_apex] não é um estado de ápice
   *[numerical] falha numérica
}

## A estabilidade em palavras

stability-vanishes = { $motion ->
    [turns] uma perturbação desaparece em um passo e gira { $turn }° por passo
    [flips] uma perturbação desaparece em um passo e troca de lado a cada passo
   *[none] uma perturbação desaparece em um passo
}
stability-shrinks = { $motion ->
    [turns] uma perturbação cai pela metade em { $steps } passos e gira { $turn }° por passo
    [flips] uma perturbação cai pela metade em { $steps } passos e troca de lado a cada passo
   *[none] uma perturbação cai pela metade em { $steps } passos
}
stability-grows = { $motion ->
    [turns] instável: um erro de 1 mm cresce ×{ $factor } por passo e gira { $turn }° por passo
    [flips] instável: um erro de 1 mm cresce ×{ $factor } por passo e troca de lado a cada passo
   *[none] instável: um erro de 1 mm cresce ×{ $factor } por passo
}
stability-neutral = { $motion ->
    [turns] neutra: uma perturbação não cresce nem diminui e gira { $turn }° por passo
    [flips] neutra: uma perturbação não cresce nem diminui e troca de lado a cada passo
   *[none] neutra: uma perturbação não cresce nem diminui
}

## Avisos e anúncios

notice-earlier-hidden = ({ $count ->
    [one] { $count } aviso anterior não mostrado
   *[other] { $count } avisos anteriores não mostrados
})
notice-no-workers = Web Workers indisponíveis: calculando na thread principal
notice-from-disk = aberto do disco: { $notice }
notice-fixed-worker-replaced = o worker de pontos fixos falhou ({ $reason }): um novo worker assume seu lugar e é consultado de novo
notice-fixed-worker-main-thread = { $again ->
    [yes] o worker de pontos fixos falhou de novo ({ $reason }): os pontos fixos são calculados na thread principal (a animação pode pausar um instante)
   *[no] o worker de pontos fixos falhou ({ $reason }): os pontos fixos são calculados na thread principal (a animação pode pausar um instante)
}
notice-map-worker-failed = o worker { $worker } do mapa falhou ({ $reason }): { $outcome }
map-outcome-replaced = um novo worker assume seu lugar
map-outcome-none-left = o mapa não pode ser calculado
map-outcome-going-on = { $workers ->
    [one] o mapa continua com { $workers } worker
   *[other] o mapa continua com { $workers } workers
}
map-outcome-stopped = o mapa parou: { $cells } células a partir de α0, k = { $alpha }°, { $k } kN/m falharam duas vezes, cada vez com seu worker
worker-reason-not-started = ele não iniciou em { $seconds } s
worker-reason-no-answer = ele não respondeu em { $seconds } s
worker-reason-silent = ele parou de responder
worker-reason-could-not-load = ele não pôde ser carregado
notice-cannot-start = não é possível começar: { $reason }
notice-simulation-stopped = simulação parada: { $reason }
notice-push-not-applied = empurrão não aplicado: { $reason }
notice-not-a-number = { $key } ignorado: não é um número (permitido { $allowed })
notice-outside = { $name } = { $value } está fora de { $allowed }: usando { $using }
notice-box-not-a-number = { $name }: não é um número (permitido { $allowed }); mantido { $kept }
quantity-apex-height = altura de ápice
range = { $from }–{ $to } { $unit }
range-whole = números inteiros 1–{ $max }
notice-speed-not-offered = speed = { $value } não é oferecido ({ $offered }): usando { $using }×
notice-expected-flag = { $key } ignorado: esperado 1 ou 0
notice-basin-not-whole = basin_n = { $value } ignorado: não é um número inteiro (permitido { $allowed })
notice-basin-outside = basin_n = { $value } está fora de 1–{ $max }: usando { $using }
notice-value-too-long = { $key } ignorado: valor longo demais
notice-ignored-preset = preset ignorado: esperado { $names }
notice-ignored-layout = layout ignorado: esperado present ou default
notice-ignored-theme = { $key } ignorado: esperado projector ou default
notice-ignored-start = start ignorado: esperado fp ou apex
notice-ignored-gait = gait ignorado: esperado walking ou running
notice-ignored-panel = panels ignorado: um nome desconhecido (permitidos { $names })
notice-ignored-section = section ignorado: esperados quatro números dx_from,dx_to,y_from,y_to (m), from < to, y > 0
notice-ignored-vary = vary ignorado: esperado alpha, k ou energy
notice-ignored-branch = branch ignorado: esperado y ou lambda
notice-ignored-lang = lang ignorado: esperado { $languages }
notice-embed-ignored-param = params.{ $key } ignorado: esperado um de { $allowed }
notice-embed-param-type = params.{ $key } ignorado: esperado um número ou um texto curto
notice-embed-push-outside = altura do empurrão = { $value } está fora de { $allowed }: usando { $using }
list-separator = {", "}
list-or = { $first } ou { $last }
announce-preset = predefinição { $name }
announce-nothing-to-play = nenhum início válido: nada para reproduzir
announce-push-next = empurrão de { $mm } mm no próximo ápice
announce-pushed = empurrado: ápice { $mm } mm
announce-moved = movido para α0 { $alpha }°, k { $k } kN/m
announce-started-apex = iniciado do ápice Δx = { $dx } m, y = { $y } m

## Palco, incorporação

stage-panel =
    .aria-label = Animação
stage-canvas =
    .aria-label = A massa pontual caminha sobre duas pernas-mola
stage-searching = Procurando o ponto fixo…
stage-no-start = Nenhum início válido: escolha outra altura de ápice ou outra energia.
stage-caption-searching = procurando o ponto fixo…
stage-clock = t = { $time } s
stage-ground-mark = { $metres } m
fullscreen = Tela cheia
    .title = Mostrar o bslip na tela inteira
fullscreen-exit = Sair da tela cheia
embed-focus-hint = As teclas controlam o bslip · Esc volta à página

## Gráficos ao vivo, padrão de apoio

plots-panel =
    .aria-label = Gráficos ao vivo
plots-canvas =
    .aria-label = Ao vivo: forças de reação do solo, deslocamento vertical e energias
plots-canvas-present =
    .aria-label = Ao vivo: forças de reação do solo da perna esquerda e da direita e sua soma
plot-time-axis = tempo [s]
plot-grf-axis = FRS [PC]
plot-fy-left = Fy esquerda
plot-fy-right = Fy direita
plot-fy-sum = Fy soma
plot-fx-dashed = Fx tracejada
plot-dy-axis = Δy [m]
plot-dy-legend = Δy = y − l0 sin α0
plot-energy-axis = ΔE [J]
pattern-panel =
    .aria-label = Padrão de apoio em estado estacionário
pattern-canvas =
    .aria-label = Padrão da fase de apoio do ponto fixo atual, como na figura 3 do artigo
pattern-title-searching = Padrão de apoio em estado estacionário: procurando…
pattern-title = Apoio no ponto fixo estável ({ $time } s)
pattern-title-none = { $gait ->
    [walking] Nenhum ponto fixo estável de caminhada: nenhum estado estacionário
   *[running] Nenhum ponto fixo estável de corrida: nenhum estado estacionário
}
pattern-axis-time = tempo desde o contato (s)
pattern-axis-stance = apoio (%)
pattern-axis-grf = FRS (PC)
pattern-axis-dy = Δy (m)
pattern-axis-energy = ΔE (J)
pattern-pendulum = pêndulo invertido
pattern-pendulum-short = pêndulo

## O mapa α0 × k

map-panel =
    .aria-label = Mapa de parâmetros
map-canvas =
    .aria-label = Mapa das marchas segundo o ângulo de ataque e a rigidez na energia atual
map-hint = Passe o mouse sobre o mapa para ver uma célula; clique (ou Enter) para levar os controles até lá.
map-cell = α0 = { $alpha }°, k = { $k } kN/m: { $what }
map-cell-not-computed = ainda não calculada
map-cell-filled = { $class } (como as células calculadas ao redor)
map-cell-computed = { $shown ->
    [both] { $class }, |λ|max = { $lambda }, v = { $speed } m/s
    [lambda] { $class }, |λ|max = { $lambda }
    [speed] { $class }, v = { $speed } m/s
   *[none] { $class }
}
map-axis-alpha = α0 [graus]
map-axis-k = k [kN/m]
map-tick-alpha = { $alpha }°
map-progress-refining = Es = { $energy } J · refinando as fronteiras… { $cells } células
map-progress-coarse = Es = { $energy } J · grade grossa… { $cells } células
map-progress-idle = Es = { $energy } J
map-no-stable-gait = nenhuma marcha estável aqui
map-no-workers = precisa de Web Workers, e este navegador não iniciou nenhum
map-workers-failed = os workers do mapa falharam (veja o aviso)
map-stopped = parado: algumas células falharam duas vezes (veja o aviso)
map-cell-on-curve = { $cell } · sobre uma fronteira: { $curve }
map-curve = { $kind ->
    [fold] dobra: um autovalor chega a +1, duas marchas se encontram e desaparecem
    [period_doubling] duplicação de período: um autovalor passa por −1
    [neimark_sacker] Neimark–Sacker: um par complexo de autovalores cruza o círculo unitário
    [pitchfork] ponto de bifurcação: a marcha simétrica e a assimétrica trocam de estabilidade
   *[branch_end] fim de uma marcha: um passo deixa de existir
}
map-curve-short = { $kind ->
    [fold] dobra (λ = +1)
    [period_doubling] duplicação de período (λ = −1)
    [neimark_sacker] Neimark–Sacker (|λ| = 1)
    [pitchfork] ponto de bifurcação
   *[branch_end] fim de uma marcha
}
map-progress-curves = Es = { $energy } J · traçando as curvas de fronteira… { $cells } células
map-progress-complete = Es = { $energy } J · completo em { $seconds } s ({ $curves ->
    [one] { $curves } curva de fronteira
   *[other] { $curves } curvas de fronteira
}, { $cells } células calculadas)
class-none = nenhuma marcha estável
class-walking = caminhada, { $peaks ->
    [one] { $peaks } pico
   *[other] { $peaks } picos
}, { $symmetric ->
    [yes] simétrica
   *[no] assimétrica
}
class-walking-or-more = caminhada, { $peaks }+ picos, { $symmetric ->
    [yes] simétrica
   *[no] assimétrica
}
class-running = corrida
class-walking-and-running = caminhada e corrida

## O mapa de retorno

returnmap-panel =
    .aria-label = Mapa de retorno
returnmap-tools =
    .aria-label = Vista do mapa de retorno
returnmap-title = Mapa de retorno
returnmap-zoom-in = Ampliar
    .title = Ampliar em torno do cursor ou do ponto fixo estável (+)
returnmap-zoom-out = Reduzir
    .title = Reduzir (−)
returnmap-whole = Seção inteira
    .title = Toda a região onde existem estados de ápice
returnmap-steps = N
    .title = O máximo de passos por célula da bacia
returnmap-ghost = Fantasma
    .title = Um segundo caminhante esmaecido na órbita própria do ponto fixo estável
returnmap-csv = Bacia CSV
    .title = Baixar a grade da bacia como CSV
returnmap-png = PNG
    .title = Baixar o mapa de retorno como PNG
returnmap-canvas =
    .aria-label = Mapa de retorno dos ápices: os ápices ao vivo, os pontos fixos com suas direções próprias e a bacia de atração; clique para iniciar o caminhante num estado de ápice, setas e Enter pelo teclado
returnmap-legend =
    .aria-label = Legenda da bacia
returnmap-points =
    .aria-label = Pontos fixos em palavras
returnmap-hint = Clique num ponto da seção (ou use as setas e Enter) para iniciar ali o caminhante.
returnmap-info = { $progress }. { $cursor }
returnmap-progress-checked = bacia em N = { $steps } passos: { $columns } × { $rows } células, todas calculadas (resolução completa após { $full } s, todas as células após { $all } s)
returnmap-progress-checking = bacia em N = { $steps } passos: { $columns } × { $rows } células, { $computed } calculadas ({ $full } s); verificando o resto, dentro de blocos cujos cantos coincidem{ $held ->
    [yes] {", "}quando o mapa terminar
   *[no] {""}
}…
returnmap-progress-computing = bacia em N = { $steps } passos: calculando, { $computed } de { $cells } células, espaçamento { $spacing }…
returnmap-progress-waiting = bacia em N = { $steps } passos: aguardando o mapa α0 × k, cujo painel está à vista; { $computed } de { $cells } células até agora…
returnmap-cursor-walking = Δx = { $dx } m, y = { $y } m: { $what }
returnmap-cursor-running = y = { $y } m: { $what }
returnmap-not-computed = não calculada
returnmap-arrives = chega a { $target } em { $steps ->
    [one] { $steps } passo
   *[other] { $steps } passos
}
returnmap-fails-at = { $failure } no passo { $step }
returnmap-wanders = ainda vagando após N passos
returnmap-attractor = atrator { $number }
returnmap-fixed-point = nº { $number }
returnmap-legend-arrives = chega a { $target } (0 … { $steps } passos)
returnmap-legend-fails = falha: { $failure }
returnmap-legend-wanders = ainda vagando após { $steps } passos
returnmap-point = nº { $number } { $stable ->
    [yes] estável
   *[no] instável
} em { $at }, |λ|max = { $lambda }: { $words }
returnmap-marker = nº { $number } |λ|max { $lambda }
returnmap-no-basin = sem bacia
returnmap-no-basin-reason = sem bacia: { $reason }
returnmap-needs-workers = a bacia precisa dos Web Workers do mapa, e nenhum está rodando
returnmap-stopped = a bacia parou: um lote de { $cells } células falhou duas vezes, cada vez com seu worker
returnmap-axis-dx = Δx = x_COM − x_pé no ápice (m)
returnmap-axis-y = altura de ápice y (m)
returnmap-axis-yi = altura de ápice y_i (m)
returnmap-axis-next = próximo ápice y_i+1 (m)

## The branches panel (issue 19)

branches-panel =
    .aria-label = Ramos
branches-tools =
    .aria-label = Vista dos ramos
branches-title = Ramos
branches-show = Mostrar
branches-axis =
    .title = O que o ramo mostra em função do último controle deslizante movido
branches-axis-y = altura do ápice y*
branches-axis-lambda = |λ|max
branches-canvas =
    .aria-label = Os pontos fixos da marcha atual enquanto o parâmetro do último controle movido percorre sua faixa: estáveis em linha contínua, instáveis tracejados, cada mudança marcada; um clique move o controle para lá
branches-changes =
    .aria-label = As mudanças do ramo em palavras
branches-plot-title = { $gait ->
    [walking] caminhada conforme { $param } varia
   *[running] corrida conforme { $param } varia
}
branches-no-change = Nenhuma mudança ao longo deste ramo na faixa do controle.
branches-none = Sem ramo: { $reason }
branches-none-here = Nenhum ramo aqui (veja abaixo)
branches-mark-neimark-sacker = NS
branches-mark-period-doubling = PD
branches-mark-fold = dobra
branches-mark-pitchfork = BP
branches-mark-end = fim
branches-following = Seguindo o ramo…
notice-branches-worker-replaced = o worker dos ramos falhou ({ $reason }): um novo worker toma seu lugar e é consultado de novo
notice-branches-worker-main-thread = { $again ->
    [yes] o worker dos ramos falhou de novo ({ $reason }): os ramos são calculados na thread principal (a animação pode pausar brevemente)
   *[no] o worker dos ramos falhou ({ $reason }): os ramos são calculados na thread principal (a animação pode pausar brevemente)
}
notice-locale-failed = { $file }: { $reason } (a página continua em { $language })

## A branch's changes (studies::continuation, bslip::words::change)

change-at = { $param ->
    [alpha] α0 = { $value }°
    [k] k = { $value } kN/m
   *[energy] Es = { $value } J
}
change-side = { $side ->
    [below] abaixo
   *[above] acima
}
change-gait = { $gait ->
    [walking-two] caminhada de período dois
    [running-two] corrida de período dois
    [walking] caminhada
   *[running] corrida
}
change-ns = { $stability ->
    [loses] em { $at } o par complexo de autovalores sai do círculo unitário: { $side } disso, uma perturbação não se extingue mais, mas circula o ponto fixo numa espiral crescente de { $turn }° por passo
    [gains] em { $at } o par complexo de autovalores entra no círculo unitário: { $side } disso, uma perturbação volta em espiral ao ponto fixo, { $turn }° por passo
   *[other] em { $at } o par complexo de autovalores cruza o círculo unitário, girando { $turn }° por passo
}
change-pd = { $stability ->
    [loses] em { $at } um autovalor passa por −1: uma marcha de período dois, alternando dois passos diferentes, se ramifica; { $side } disso, uma perturbação troca de lado a cada passo e cresce, e a { $gait } perde a estabilidade
    [gains] em { $at } um autovalor passa por −1: uma marcha de período dois, alternando dois passos diferentes, se ramifica; { $side } disso, uma perturbação troca de lado a cada passo e se extingue: a { $gait } é estável
   *[other] em { $at } um autovalor passa por −1: uma marcha de período dois, alternando dois passos diferentes, se ramifica; a { $gait } é instável dos dois lados
}
change-fold = { $stable ->
    [yes] em { $at } esta { $gait } encontra uma instável e ambas desaparecem (um autovalor chega a +1): { $side } de { $at } não existe tal marcha
   *[no] em { $at } esta { $gait } encontra outra e ambas desaparecem (um autovalor chega a +1): { $side } de { $at } não existe tal marcha
}
change-pitchfork = { $stability ->
    [loses] em { $at } { $which } e as duas trocam a estabilidade (um autovalor passa por +1): { $side } disso, esta marcha é instável e a outra assume a estabilidade
    [gains] em { $at } { $which } e as duas trocam a estabilidade (um autovalor passa por +1): { $side } disso, esta marcha é a estável
   *[other] em { $at } { $which } e as duas trocam a estabilidade (um autovalor passa por +1): nenhuma é estável aqui
}
change-pitchfork-which = { $symmetric ->
    [yes] a marcha simétrica encontra um ramo de marchas assimétricas
   *[no] esta marcha assimétrica cruza a simétrica
}
change-end = em { $at } termina a { $gait }: { $why }
change-end-took-off = o apoio duplo se reduz a nada: além disso, a perna de apoio decola antes que a outra pouse
change-end-leading-leg = além disso, a perna dianteira decolaria antes da traseira no apoio duplo
change-end-fell = além disso, o modelo cai: a perna em balanço pousa de novo, ou o próximo ápice fica abaixo da altura de contato
change-end-turned-back = além disso, a velocidade de avanço cai a zero e o modelo volta para trás
change-end-double-support = além disso, a segunda perna toca o chão durante o apoio
change-end-no-apex = além disso, o passo não alcança nenhum ápice
change-end-leg-too-long = a perna de apoio atinge seu comprimento de repouso no ápice: além disso, o ápice precisaria de uma perna mais longa que l0
change-end-below-touchdown = o ápice desce à altura de contato l0 sin α0: além disso, a perna em balanço estaria dentro do chão
change-end-energy-too-low = a velocidade de avanço no ápice cai a zero
change-end-not-computable = além disso, o passo não pode ser calculado
change-end-not-smooth = a sequência de eventos do passo muda ali (por ex., surge um novo ápice), e o ramo não pode ser seguido além
change-end-params = os parâmetros saem da faixa permitida
