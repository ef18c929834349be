### bslip：页面的简体中文文字。
### Review-status: wanted — written by bslip's developers, not yet reviewed by a native speaker.
### Ids and placeables as in en.ftl (docs/translating.md).

## 页面 (index.html)

page-title = bslip — 双足弹簧-质量模型：行走与奔跑
page-description = 行走与奔跑的交互式双足弹簧-质量模型（Geyer, Seyfarth & Blickhan 2006）
page-skip = 跳到动画
page-abbr = bslip
    .title = 双足弹簧负载倒立摆
page-subtitle = 双足弹簧-质量模型：行走与奔跑
page-noscript = 本实验室需要 JavaScript 和 WebAssembly。
page-footer-rich = 模型：H. Geyer, A. Seyfarth, R. Blickhan (2006) <i>Compliant leg behaviour explains basic dynamics of walking and running</i>, Proc. R. Soc. B 273:2861–2867。 m = { $mass } kg，l<sub>0</sub> = { $leg } m，g = { $gravity } m/s²。
lang-menu = 语言
    .aria-label = 页面语言

## 预设与工具

presets-label = 预设
    .aria-label = 预设
preset-run = 奔跑
preset-title = α0 { $alpha }°，k { $k } kN/m，Es { $energy } J：{ $description }
preset-description-a = 对称行走，M 形竖直力
preset-description-b = 不对称行走，第一个力峰更高
preset-description-c = 平缓行走，竖直起伏小
preset-description-running = 约 5 m/s 的弹簧-质量奔跑
tool-share = 分享
    .title = 复制指向此状态的链接
tool-embed = 嵌入
    .title = 复制用于课程页面的 iframe 代码
tool-csv = CSV
    .title = 以 CSV 下载绘图数据
tool-png = PNG
    .title = 以 PNG 下载动画和曲线图
tool-projector = 投影
    .title = 适合投影仪的高对比度配色

## 提示栏、分享、帮助

notice-dismiss = 关闭
    .aria-label = 关闭提示
share-label = 链接
share-close = 关闭
share-link-label = 指向此状态的链接
share-embed-label = 嵌入代码
share-iframe-title = bslip：双足弹簧-质量模型
help-panel =
    .aria-label = 帮助
help-heading = 使用方法
help-keys-rich = <kbd>空格</kbd> 播放 / 暂停，<kbd>N</kbd> 下一事件，<kbd>A</kbd> 下一顶点，<kbd>R</kbd> 重置，<kbd>P</kbd> 推动，<kbd>?</kbd> 本帮助。
help-sliders-rich = 滑块可用方向键移动（在数字框中按住 <kbd>Shift</kbd> 步长更大）。
help-restart = 改变参数后，步行者从新的稳定不动点（若存在）或所选的顶点高度重新开始。
help-model = 模型：一个质点架在两条无质量的线性弹簧腿上（Geyer, Seyfarth & Blickhan 2006）。摆动腿保持在着地角 α0，当身体下降到 l0 sin α0 时着地；支撑腿恢复到静止长度时离地。

## 课程

lesson-panel =
    .aria-label = 课程
lesson-try-label = 试一试：
lesson-question-label = 问题：
lesson-scenes =
    .aria-label = 场景
lesson-back = 上一个
lesson-next = 下一个
lesson-keys-rich = <kbd>PageUp</kbd> / <kbd>PageDown</kbd>
lesson-count = 第 { $scene } 个场景，共 { $scenes } 个
lesson-failed-title = 课程 { $name }
lesson-not-loaded = 未加载
lesson-cannot-show = 无法显示此课程
lesson-ignored-scene = 已忽略 scene：应为 1–{ $scenes }

## 参数与播放

controls-panel =
    .aria-label = 参数与播放
controls-heading = 参数
param-alpha = 着地角
param-alpha-number =
    .aria-label = 着地角（度）
param-k = 腿刚度
param-k-number =
    .aria-label = 腿刚度（千牛每米）
param-energy = 系统能量
param-energy-number =
    .aria-label = 系统能量（焦耳）
unit-deg = 度
start-legend = 起点
start-fp = 稳定不动点
start-apex = 顶点高度
start-apex-y = 顶点高度
start-apex-y-number =
    .aria-label = 顶点高度（米）
gait-label = 步态
gait-walking = 行走
gait-running = 奔跑
playback =
    .aria-label = 播放
play-play = 播放
play-pause = 暂停
step-event = 下一事件
step-apex = 下一顶点
reset = 重置
push = 推动
    .title = 把下一个顶点抬高一个推动高度，观察步态恢复还是失败
push-size = 推动高度
    .aria-label = 推动高度
push-option = { $mm } mm
speed-label = 速度
speed-option = { $speed }×

## 读数

readouts-panel =
    .aria-label = 步态与稳定性
readout-gait = 步态
readout-phase = 阶段
readout-speed = 速度
readout-step-length = 步长
readout-fixed-point = 不动点
readout-eigenvalues = 特征值
readout-stability = 稳定性
readout-in-words = 文字说明
readout-waiting = 正在等待不动点…
readout-no-start = 没有有效的起点
readout-speed-value = { $speed } m/s
readout-length-value = { $length } m
readout-searching = 正在搜索…
readout-invalid-params = 参数无效
readout-fp-walking = Δx* = { $dx } m，y* = { $y } m
readout-fp-running = y* = { $y } m
eigen-complex = { $re }{"\u00A0"}{ $sign }{"\u00A0"}{ $im }i
eigen-separator = {", "}
readout-eigenvalues-value = { $list }   (|{"\u2060"}λ|{"\u2060"}max{"\u00A0"}={"\u00A0"}{ $max })
readout-stable = 稳定
readout-unstable = 不稳定
readout-no-periodic-gait = 没有周期步态
readout-no-fixed-point = { $gait ->
    [walking] 没有行走不动点
   *[running] 没有奔跑不动点
}
readout-gait-kind = { $stable ->
    [yes] 稳定的周期步态（稳态）
   *[no] 不稳定的周期步态（不是稳态：扰动会增长）
}
readout-gait-summary = { $kind }：{ $speed } m/s，步长 { $step } m，{ $peaks } 个地面反作用力峰，{ $symmetric ->
    [yes] 对称
   *[no] 不对称
}，能量回收 { $recovery } %
readout-fixed-points-count = · 共 { $count } 个{ $gait ->
    [walking] 行走
   *[running] 奔跑
}不动点
readout-started-from-apex = 从顶点高度开始：{ $reason }。
readout-found-from-start = 由牛顿法从前一组参数的步态出发求得：从 { $seeds } 个种子出发的搜索在此找不到稳定步态（其吸引域不含任何种子）。
reason-no-stable-fixed-point = { $gait ->
    [walking] 此处没有稳定的行走不动点
   *[running] 此处没有稳定的奔跑不动点
}

## 进行中的步态、阶段、失败

status-starting = 开始
status-walking = 行走（{ $steps } 步）
status-running = 奔跑（{ $steps } 步）
status-failed = { $steps } 步后{ $failure ->
    [fell] 摔倒
    [took_off] 腾空
    [turned_back] 向后折返
    [leading_leg_lifted] 绊倒
    [double_support] 双腿着地
   *[other] 停止
}：{ $reason }
phase = { $phase ->
    [flight] 腾空期
    [single] 单腿支撑
   *[double] 双腿支撑
}
failure-turned-back = 在 t = { $time } s 时向后折返
failure-took-off = 在 t = { $time } s 时于单腿支撑中腾空
failure-fell = 在 t = { $time } s 时摔倒（质心高度 { $y } m）
failure-leading-leg-lifted = 在 t = { $time } s 时前腿先离地
failure-double-support = 在 t = { $time } s 时奔跑步中第二条腿着地
failure-no-apex = { $limit } s 内没有顶点
failure-non-finite = 积分失败：状态在 t = { $time } s 时变为非有限值
failure-step-too-small = 积分失败：在 t = { $time } s 时步长过小
failure-work-limit = 在 t = { $time } s 时达到计算上限
failure-ended = 模拟已结束
apex-not-finite = 顶点状态不是有限数
apex-below-ground = 顶点 y = { $y } m 不在地面之上
apex-leg-too-long = 支撑腿将长 { $length } m，超过其静止长度 l0 = { $l0 } m
apex-below-touchdown = 顶点 y = { $y } m 低于着地高度 y_TD = l0 sin α0 = { $ytd } m（摆动腿会插入地面）
apex-energy-too-low = Es = { $energy } J 低于该顶点处 { $needed } J 的势能与弹性能
failure-kind = { $kind ->
    [fell] 摔倒
    [took_off] 腾空
    [turned_back] 向后折返
    [leading_leg_lifted] 前腿先离地
    [double_support] 双腿着地
    [no_apex] 没有顶点
    [invalid_apex] 不是顶点状态
   *[numerical] 数值失败
}

## 稳定性的文字说明

stability-vanishes = { $motion ->
    [turns] 扰动在一步内消失，并且每步转动 { $turn }°
    [flips] 扰动在一步内消失，并且每步换边
   *[none] 扰动在一步内消失
}
stability-shrinks = { $motion ->
    [turns] 扰动在 { $steps } 步内减半，并且每步转动 { $turn }°
    [flips] 扰动在 { $steps } 步内减半，并且每步换边
   *[none] 扰动在 { $steps } 步内减半
}
stability-grows = { $motion ->
    [turns] 不稳定：1 mm 的误差每步增长 ×{ $factor }，并且每步转动 { $turn }°
    [flips] 不稳定：1 mm 的误差每步增长 ×{ $factor }，并且每步换边
   *[none] 不稳定：1 mm 的误差每步增长 ×{ $factor }
}
stability-neutral = { $motion ->
    [turns] 中性：扰动既不增长也不减小，并且每步转动 { $turn }°
    [flips] 中性：扰动既不增长也不减小，并且每步换边
   *[none] 中性：扰动既不增长也不减小
}

## 提示与播报

notice-earlier-hidden = （另有 { $count } 条较早的提示未显示）
notice-no-workers = Web Worker 不可用：在主线程上计算
notice-from-disk = 从磁盘打开：{ $notice }
notice-fixed-worker-replaced = 不动点 worker 失败（{ $reason }）：由新的 worker 接替并重新请求
notice-fixed-worker-main-thread = { $again ->
    [yes] 不动点 worker 再次失败（{ $reason }）：不动点改在主线程上计算（动画可能短暂停顿）
   *[no] 不动点 worker 失败（{ $reason }）：不动点改在主线程上计算（动画可能短暂停顿）
}
notice-map-worker-failed = 参数图 worker { $worker } 失败（{ $reason }）：{ $outcome }
map-outcome-replaced = 由新的 worker 接替
map-outcome-none-left = 无法计算参数图
map-outcome-going-on = 参数图以 { $workers } 个 worker 继续计算
map-outcome-stopped = 参数图已停止：从 α0, k = { $alpha }°, { $k } kN/m 起的 { $cells } 个单元两次失败，每次都连同其 worker
worker-reason-not-started = 它未能在 { $seconds } s 内启动
worker-reason-no-answer = 它未能在 { $seconds } s 内回复
worker-reason-silent = 它不再回复
worker-reason-could-not-load = 它无法加载
notice-cannot-start = 无法开始：{ $reason }
notice-simulation-stopped = 模拟已停止：{ $reason }
notice-push-not-applied = 推动未执行：{ $reason }
notice-not-a-number = 已忽略 { $key }：不是数字（允许 { $allowed }）
notice-outside = { $name } = { $value } 超出 { $allowed }：改用 { $using }
notice-box-not-a-number = { $name }：不是数字（允许 { $allowed }）；保留 { $kept }
quantity-apex-height = 顶点高度
range = { $from }–{ $to } { $unit }
range-whole = 整数 1–{ $max }
notice-speed-not-offered = speed = { $value } 不可选（{ $offered }）：改用 { $using }×
notice-expected-flag = 已忽略 { $key }：应为 1 或 0
notice-basin-not-whole = 已忽略 basin_n = { $value }：不是整数（允许 { $allowed }）
notice-basin-outside = basin_n = { $value } 超出 1–{ $max }：改用 { $using }
notice-value-too-long = 已忽略 { $key }：值太长
notice-ignored-preset = 已忽略 preset：应为 { $names }
notice-ignored-layout = 已忽略 layout：应为 present 或 default
notice-ignored-theme = 已忽略 { $key }：应为 projector 或 default
notice-ignored-start = 已忽略 start：应为 fp 或 apex
notice-ignored-gait = 已忽略 gait：应为 walking 或 running
notice-ignored-panel = 已忽略 panels：未知的名称（允许 { $names }）
notice-ignored-section = 已忽略 section：应为四个数 dx_from,dx_to,y_from,y_to (m)，from < to，y > 0
notice-ignored-vary = 已忽略 vary：应为 alpha、k 或 energy
notice-ignored-branch = 已忽略 branch：应为 y 或 lambda
notice-ignored-lang = 已忽略 lang：应为 { $languages }
notice-embed-ignored-param = 已忽略 params.{ $key }：应为 { $allowed } 之一
notice-embed-param-type = 已忽略 params.{ $key }：应为数字或短字符串
notice-embed-push-outside = 推动高度 = { $value } 超出 { $allowed }：改用 { $using }
list-separator = {"、"}
list-or = { $first } 或 { $last }
announce-preset = 预设 { $name }
announce-nothing-to-play = 没有有效的起点：无可播放
announce-push-next = 在下一个顶点推动 { $mm } mm
announce-pushed = 已推动：顶点 { $mm } mm
announce-moved = 已移到 α0 { $alpha }°，k { $k } kN/m
announce-started-apex = 从顶点 Δx = { $dx } m，y = { $y } m 开始

## 动画区、嵌入

stage-panel =
    .aria-label = 动画
stage-canvas =
    .aria-label = 质点用两条弹簧腿行走
stage-searching = 正在搜索不动点…
stage-no-start = 没有有效的起点：请选择其他顶点高度或能量。
stage-caption-searching = 正在搜索不动点…
stage-clock = t = { $time } s
stage-ground-mark = { $metres } m
fullscreen = 全屏
    .title = 在整个屏幕上显示 bslip
fullscreen-exit = 退出全屏
embed-focus-hint = 按键控制 bslip · Esc 返回页面

## 实时曲线、支撑相模式

plots-panel =
    .aria-label = 实时曲线
plots-canvas =
    .aria-label = 实时地面反作用力、竖直位移和能量
plots-canvas-present =
    .aria-label = 左右腿的实时地面反作用力及其合力
plot-time-axis = 时间 [s]
plot-grf-axis = 地面反作用力 [体重]
plot-fy-left = Fy 左
plot-fy-right = Fy 右
plot-fy-sum = Fy 合计
plot-fx-dashed = Fx 虚线
plot-dy-axis = Δy [m]
plot-dy-legend = Δy = y − l0 sin α0
plot-energy-axis = ΔE [J]
pattern-panel =
    .aria-label = 稳态支撑相模式
pattern-canvas =
    .aria-label = 当前不动点的支撑相模式，如论文图 3
pattern-title-searching = 稳态支撑相模式：正在搜索…
pattern-title = 稳定不动点处的支撑相（{ $time } s）
pattern-title-none = { $gait ->
    [walking] 没有稳定的行走不动点：没有稳态
   *[running] 没有稳定的奔跑不动点：没有稳态
}
pattern-axis-time = 着地后时间 (s)
pattern-axis-stance = 支撑相 (%)
pattern-axis-grf = 地面反作用力（体重）
pattern-axis-dy = Δy (m)
pattern-axis-energy = ΔE (J)
pattern-pendulum = 倒立摆
pattern-pendulum-short = 倒立摆

## α0 × k 参数图

map-panel =
    .aria-label = 参数图
map-canvas =
    .aria-label = 当前能量下按着地角和刚度划分的步态图
map-hint = 将鼠标悬停在图上查看单元；单击（或按 Enter）把滑块移到该处。
map-cell = α0 = { $alpha }°，k = { $k } kN/m：{ $what }
map-cell-not-computed = 尚未计算
map-cell-filled = { $class }（与周围已计算的单元相同）
map-cell-computed = { $shown ->
    [both] { $class }，|λ|max = { $lambda }，v = { $speed } m/s
    [lambda] { $class }，|λ|max = { $lambda }
    [speed] { $class }，v = { $speed } m/s
   *[none] { $class }
}
map-axis-alpha = α0 [度]
map-axis-k = k [kN/m]
map-tick-alpha = { $alpha }°
map-progress-refining = Es = { $energy } J · 正在细化边界… { $cells } 个单元
map-progress-coarse = Es = { $energy } J · 粗网格… { $cells } 个单元
map-progress-idle = Es = { $energy } J
map-no-stable-gait = 此处没有稳定步态
map-no-workers = 需要 Web Worker，而此浏览器没有启动任何一个
map-workers-failed = 参数图的 worker 失败（见提示）
map-stopped = 已停止：部分单元两次失败（见提示）
map-cell-on-curve = { $cell } · 在边界上：{ $curve }
map-curve = { $kind ->
    [fold] 折叠：一个特征值达到 +1，两种步态相遇并消失
    [period_doubling] 倍周期：一个特征值穿过 −1
    [neimark_sacker] Neimark–Sacker：一对复特征值穿过单位圆
    [pitchfork] 分岔点：对称步态与非对称步态交换稳定性
   *[branch_end] 步态的终点：一步不再存在
}
map-curve-short = { $kind ->
    [fold] 折叠 (λ = +1)
    [period_doubling] 倍周期 (λ = −1)
    [neimark_sacker] Neimark–Sacker (|λ| = 1)
    [pitchfork] 分岔点
   *[branch_end] 步态终点
}
map-progress-curves = Es = { $energy } J · 正在追踪边界曲线… { $cells } 个单元
map-progress-complete = Es = { $energy } J · 完成用时 { $seconds } s（{ $curves } 条边界曲线，已计算 { $cells } 个单元）
class-none = 没有稳定步态
class-walking = 行走，{ $peaks } 个峰，{ $symmetric ->
    [yes] 对称
   *[no] 不对称
}
class-walking-or-more = 行走，{ $peaks }+ 个峰，{ $symmetric ->
    [yes] 对称
   *[no] 不对称
}
class-running = 奔跑
class-walking-and-running = 行走和奔跑

## 返回映射

returnmap-panel =
    .aria-label = 返回映射
returnmap-tools =
    .aria-label = 返回映射视图
returnmap-title = 返回映射
returnmap-zoom-in = 放大
    .title = 围绕光标或稳定不动点放大 (+)
returnmap-zoom-out = 缩小
    .title = 缩小 (−)
returnmap-whole = 整个截面
    .title = 存在顶点状态的整个区域
returnmap-steps = N
    .title = 吸引域每个单元的最大步数
returnmap-ghost = 幽灵
    .title = 在稳定不动点自身轨道上的淡色第二个步行者
returnmap-csv = 吸引域 CSV
    .title = 以 CSV 下载吸引域网格
returnmap-png = PNG
    .title = 以 PNG 下载返回映射
returnmap-canvas =
    .aria-label = 顶点返回映射：实时顶点、带特征方向的不动点和吸引域；单击可让步行者从某个顶点状态开始，也可用方向键和 Enter
returnmap-legend =
    .aria-label = 吸引域图例
returnmap-points =
    .aria-label = 不动点的文字说明
returnmap-hint = 单击截面上的一点（或用方向键和 Enter），让步行者从那里开始。
returnmap-info = { $progress }。{ $cursor }
returnmap-progress-checked = N = { $steps } 步内的吸引域：{ $columns } × { $rows } 个单元，全部已计算（{ $full } s 后达到全分辨率，{ $all } s 后全部单元）
returnmap-progress-checking = N = { $steps } 步内的吸引域：{ $columns } × { $rows } 个单元，已计算 { $computed } 个（{ $full } s）；{ $held ->
    [yes] 参数图完成后
   *[no] {""}
}检查其余单元（在四角一致的块内）…
returnmap-progress-computing = N = { $steps } 步内的吸引域：正在计算，{ $cells } 个单元中的 { $computed } 个，间距 { $spacing }…
returnmap-progress-waiting = N = { $steps } 步内的吸引域：正在等待屏幕上显示的 α0 × k 图；目前 { $cells } 个单元中的 { $computed } 个…
returnmap-cursor-walking = Δx = { $dx } m，y = { $y } m：{ $what }
returnmap-cursor-running = y = { $y } m：{ $what }
returnmap-not-computed = 未计算
returnmap-arrives = { $steps } 步后到达 { $target }
returnmap-fails-at = 第 { $step } 步{ $failure }
returnmap-wanders = N 步后仍在游荡
returnmap-attractor = 吸引子 { $number }
returnmap-fixed-point = #{ $number }
returnmap-legend-arrives = 到达 { $target }（0 … { $steps } 步）
returnmap-legend-fails = 失败：{ $failure }
returnmap-legend-wanders = { $steps } 步后仍在游荡
returnmap-point = #{ $number } { $stable ->
    [yes] 稳定
   *[no] 不稳定
}，位于 { $at }，|λ|max = { $lambda }：{ $words }
returnmap-marker = #{ $number } |λ|max { $lambda }
returnmap-no-basin = 没有吸引域
returnmap-no-basin-reason = 没有吸引域：{ $reason }
returnmap-needs-workers = 吸引域需要参数图的 Web Worker，但没有一个在运行
returnmap-stopped = 吸引域已停止：一批 { $cells } 个单元两次失败，每次都连同其 worker
returnmap-axis-dx = Δx = x_COM − x_足，顶点处 (m)
returnmap-axis-y = 顶点高度 y (m)
returnmap-axis-yi = 顶点高度 y_i (m)
returnmap-axis-next = 下一顶点 y_i+1 (m)

## The branches panel (issue 19)

branches-panel =
    .aria-label = 分支
branches-tools =
    .aria-label = 分支视图
branches-title = 分支
branches-show = 显示
branches-axis =
    .title = 分支相对于最后移动的滑块显示的量
branches-axis-y = 顶点高度 y*
branches-axis-lambda = |λ|max
branches-canvas =
    .aria-label = 当最后移动的滑块的参数扫过其范围时当前步态的不动点：稳定为实线，不稳定为虚线，每个变化都有标记；点击可将滑块移到该处
branches-changes =
    .aria-label = 分支变化的文字说明
branches-plot-title = { $gait ->
    [walking] 随 { $param } 变化的行走步态
   *[running] 随 { $param } 变化的奔跑步态
}
branches-no-change = 在滑块范围内此分支没有变化。
branches-none = 没有分支：{ $reason }
branches-none-here = 此处没有分支（见下文）
branches-mark-neimark-sacker = NS
branches-mark-period-doubling = PD
branches-mark-fold = 折叠
branches-mark-pitchfork = BP
branches-mark-end = 终点
branches-following = 正在追踪分支…
notice-branches-worker-replaced = 分支计算线程失败（{ $reason }）：新的线程接替并重新请求
notice-branches-worker-main-thread = { $again ->
    [yes] 分支计算线程再次失败（{ $reason }）：分支改在主线程计算（动画可能短暂停顿）
   *[no] 分支计算线程失败（{ $reason }）：分支改在主线程计算（动画可能短暂停顿）
}
notice-locale-failed = { $file }：{ $reason }（页面保持为{ $language }）

## A branch's changes (studies::continuation, bslip::words::change)

change-at = { $param ->
    [alpha] α0 = { $value }°
    [k] k = { $value } kN/m
   *[energy] Es = { $value } J
}
change-side = { $side ->
    [below] 在其下方
   *[above] 在其上方
}
change-gait = { $gait ->
    [walking-two] 周期二行走
    [running-two] 周期二奔跑
    [walking] 行走
   *[running] 奔跑
}
change-ns = { $stability ->
    [loses] 在 { $at } 处，复共轭特征值对离开单位圆：{ $side }，扰动不再衰减，而以每步 { $turn }° 的增长螺旋绕不动点旋转
    [gains] 在 { $at } 处，复共轭特征值对进入单位圆：{ $side }，扰动以每步 { $turn }° 螺旋回到不动点
   *[other] 在 { $at } 处，复共轭特征值对穿过单位圆，每步旋转 { $turn }°
}
change-pd = { $stability ->
    [loses] 在 { $at } 处，一个特征值经过 −1：分出一个两步交替的周期二步态；{ $side }，扰动每步换边并增长，{ $gait }步态失去稳定性
    [gains] 在 { $at } 处，一个特征值经过 −1：分出一个两步交替的周期二步态；{ $side }，扰动每步换边并衰减：{ $gait }步态是稳定的
   *[other] 在 { $at } 处，一个特征值经过 −1：分出一个两步交替的周期二步态；{ $gait }步态在两侧都不稳定
}
change-fold = { $stable ->
    [yes] 在 { $at } 处，此{ $gait }步态与一个不稳定步态相遇并一同消失（一个特征值达到 +1）：{ $side }（{ $at }）没有这样的步态
   *[no] 在 { $at } 处，此{ $gait }步态与另一个步态相遇并一同消失（一个特征值达到 +1）：{ $side }（{ $at }）没有这样的步态
}
change-pitchfork = { $stability ->
    [loses] 在 { $at } 处，{ $which }，两者交换稳定性（一个特征值经过 +1）：{ $side }，此步态不稳定，另一个接过其稳定性
    [gains] 在 { $at } 处，{ $which }，两者交换稳定性（一个特征值经过 +1）：{ $side }，此步态是稳定的那个
   *[other] 在 { $at } 处，{ $which }，两者交换稳定性（一个特征值经过 +1）：此处两者都不稳定
}
change-pitchfork-which = { $symmetric ->
    [yes] 对称步态与一支非对称步态相遇
   *[no] 此非对称步态穿过对称步态
}
change-end = 在 { $at } 处，{ $gait }步态结束：{ $why }
change-end-took-off = 双支撑缩短为零：越过此处，支撑腿在另一条腿着地前离地
change-end-leading-leg = 越过此处，前腿会在双支撑中先于后腿离地
change-end-fell = 越过此处，模型摔倒：摆动腿再次着地，或下一个顶点低于着地高度
change-end-turned-back = 越过此处，前进速度降为零，模型向后转
change-end-double-support = 越过此处，第二条腿在支撑期间着地
change-end-no-apex = 越过此处，这一步达不到顶点
change-end-leg-too-long = 支撑腿在顶点达到其静止长度：越过此处，顶点需要一条比 l0 更长的腿
change-end-below-touchdown = 顶点降到着地高度 l0 sin α0：越过此处，摆动腿会在地面以下
change-end-energy-too-low = 顶点处的前进速度降为零
change-end-not-computable = 越过此处，这一步无法计算
change-end-not-smooth = 这一步的事件顺序在此改变（例如出现新的顶点），分支无法继续追踪
change-end-params = 参数离开其允许范围
