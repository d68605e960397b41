"""The report's own translations: a small gettext-like catalog, no Qt.

The report is built in English (the source language); :func:`translate_report` then passes
every heading, label, caption and cell through the catalog of the language asked for. Whole
strings are looked up first; strings with numbers or names in them are matched by the
patterns of :data:`PATTERNS`, whose parts are translated in turn. A string not in the catalog
stays English (values, designations and the user's own text are never translated).

The catalog is the report's own (:data:`ZH_CN`) over the interface's: the finished
translations of the Qt translation source's contexts :data:`SHARED_CONTEXTS` (the field
descriptions and the design's wording), read as XML without Qt, so the
report and the interface say the same thing in the same words.
"""

from __future__ import annotations

import re
import xml.etree.ElementTree as ET
from collections.abc import Callable
from dataclasses import replace
from functools import cache
from typing import TYPE_CHECKING

from afc_studio import paths

if TYPE_CHECKING:
    from afc_studio.report.content import Report

ENGLISH = "en"
CHINESE = "zh_CN"
LANGUAGES = (ENGLISH, CHINESE)

PAGE_OF_KEY = "Page {page} of {total}"
# The model assumptions of the report (afc_studio.report.content), the sources of their Chinese.
ASSUMPTIONS_EN = (
    "Preliminary design: steady state along both runs, dT/ds = C + μαT with the run resistances (2), (3) "
    "and the mean bend angle (4) of the snaked pan line; the drive split (5)–(12) puts zero tension at "
    "exactly one slack point; power (13) with the overall drive efficiency η.",
    "Fluid couplers: transmitted torque λ(i)·ρ·D⁵·ω² of the impeller speed, λ(i) interpolated "
    "monotonically from the project's table and scaled by the filling level; without couplers the motor "
    "drives the gearbox rigidly.",
    "Gearboxes: rigid stages, inertias referred to the input shaft (33); the rated loss (1 − η_G)·T_N "
    "taken four fifths in proportion to the transmitted torque and one fifth as no-load drag in "
    "proportion to speed (instead of the viscous damping of (38)).",
    "Chain: the loop split into n fixed (Euler) control volumes joined by Kelvin spring–dampers "
    "k = EA/ℓ that carry no compression; pretension as an initial stretch; Karnopp friction with "
    "separate static and sliding coefficients on the loaded and return runs; gravity along the "
    "undulating pan line; bulk either held at a constant load per metre (full or empty) or fed along the "
    "face and carried with the chain (uniform feed or shearer), as each scenario states.",
    "Every figure and check in this report is computed from the stored time series of the runs; "
    "steady values are means over the 10 s before the first event (jam, trip), else over the last 10 s.",
)
SIMPLIFIED_MOTOR_EN = (
    "Motors: the simplified catalog model (18)–(27), Kloss's formula below breakdown slip and a critical "
    "point moving linearly toward the locked rotor for start-up (skin effect), fitted to the catalog's "
    "rated, breakdown and starting torques; mechanical speed only, ideal stiff supply.")
DQ_MOTOR_EN = (
    "Motors: the two-axis (dq) model (14)–(17) of the squirrel-cage motor on stationary axes, with the "
    "equivalent circuit given in the project or estimated from the nameplate; supply voltage as the "
    "scenario states (including any dip).")

ZH_CN: dict[str, str] = {
    # title page and running heads
    "Project": "项目", "Conveyor type": "输送机型号", "Date": "日期", "Software": "软件",
    "Scenarios": "工况", "Customer": "客户", "Site": "地点", "Revision": "版本",
    "Engineer": "设计", "Checked by": "校核", "Approved by": "审批",
    "Power-train report": "动力传动系统报告", "Contents": "目录",
    "Name": "姓名", "Signature": "签字", "Prepared": "编制", "Checked": "校核", "Approved": "批准",
    "none (no scenario was run)": "无（未运行任何工况）",
    # section titles
    "Results at a glance": "结果概览", "Design inputs": "设计输入",
    "Preliminary design and selected components": "初步设计与所选部件",
    "Comparison of the scenarios": "工况对比", "Model assumptions": "模型假设",
    # table heads
    "Quantity": "物理量", "Value": "数值", "Unit": "单位", "Component": "部件",
    "Head drive": "机头驱动", "Tail drive": "机尾驱动", "Definition": "定义", "Check": "校核项",
    "Required": "要求", "Margin": "裕量", "Result": "结论", "Detail": "说明", "Figure": "指标",
    "Where / how": "位置 / 方法", "Scenario": "工况", "Evaluation": "评价",
    "Chain speed [m/s]": "链速 [m/s]", "Capacity [t/h]": "运量 [t/h]",
    "Max tension [kN]": "最大张力 [kN]", "Min tension [kN]": "最小张力 [kN]",
    "Head [% rated]": "机头 [% 额定]", "Tail [% rated]": "机尾 [% 额定]",
    "Head share [%]": "机头分担 [%]", "To steady [s]": "达到稳态 [s]",
    "PASS": "通过", "FAIL": "不通过", "N/A": "不适用",
    # input groups
    "Conveyor": "输送机", "Bulk material": "物料", "Preliminary design (stage 1)": "初步设计（阶段 1）",
    "Chain friction in the dynamic model": "动力学模型中的链条摩擦", "Model resolution": "模型分辨率",
    "Objectives of the evaluation (stage 3)": "评价目标（阶段 3）",
    "Loaded run: static / sliding coefficient": "上链（重载段）：静摩擦 / 滑动摩擦系数",
    "Return run: static / sliding coefficient": "下链（回程段）：静摩擦 / 滑动摩擦系数",
    "Project notes: sources and choices of the inputs": "项目说明：输入的来源与取值",
    # components
    "Motor": "电动机", "Fluid coupler": "液力偶合器", "Gearbox": "减速器", "Sprocket": "链轮",
    "Chain (whole loop)": "链条（整个链环）", "Designation": "型号", "Model simulated": "仿真模型",
    "simplified (catalog curve)": "简化模型（样本特性曲线）",
    "dq (two-axis electrical)": "dq 模型（双轴电气）",
    "Rated power": "额定功率", "Rated speed / synchronous speed": "额定转速 / 同步转速",
    "Rated torque": "额定转矩", "Breakdown / starting torque ratio λm / λst": "最大 / 起动转矩倍数 λm / λst",
    "Line voltage, frequency": "线电压、频率", "Rotor inertia": "转子转动惯量",
    "Active diameter D": "有效直径 D", "Impeller / turbine inertia": "泵轮 / 涡轮转动惯量",
    "Stall torque at full fill, λ(0)·ρ·D⁵·ω_N²": "满充液制动转矩 λ(0)·ρ·D⁵·ω_N²",
    "Frequency converter (no fluid coupler)": "变频器（无液力偶合器）",
    "CST clutch (no fluid coupler)": "CST 离合器（无液力偶合器）",
    "Control mode": "控制方式", "Torque limit": "转矩限值", "Speed ramp time": "速度斜坡时间",
    "speed master": "速度控制主机", "pressure ramp": "压力斜坡", "chain speed loop": "链速闭环",
    "Clutch capacity at full pressure": "满压离合器传递能力",
    "Friction faces / mean radius": "摩擦面数 / 平均半径", "Pressure ramp time": "压力斜坡时间",
    "Stage ratios": "各级传动比", "Total ratio N_eq": "总传动比 N_eq", "Efficiency": "效率",
    "Teeth / pitch radius": "齿数 / 节圆半径",
    "Chain speed at rated motor speed (no coupler slip)": "电机额定转速下的链速（不计偶合器滑差）",
    "Link d × p, strands": "链环 d × p，股数", "Mass with scrapers": "含刮板质量",
    "Axial stiffness EA, all strands": "轴向刚度 EA（全部链股）",
    "Minimum breaking force, all strands": "最小破断力（全部链股）",
    # scenario definition
    "Duration / output interval": "仿真时长 / 输出间隔", "Bulk loading": "装载",
    "Chain pretension at standstill": "静止时链条预紧力",
    "Motor switch-on, head / tail": "电机合闸时刻，机头 / 机尾",
    "Drive coupling": "驱动连接", "Coupler filling schedule": "偶合器充液计划", "Chain jam": "卡链",
    "Motor trips": "电机跳闸", "Supply voltage dip": "电网电压跌落",
    "Control volumes n / integration step": "控制体数 n / 积分步长",
    "fluid couplers": "液力偶合器", "rigid (no fluid couplers)": "刚性连接（无液力偶合器）",
    "full working fill throughout": "全程满工作充液", "none": "无",
    "full load on the upper run throughout": "上链全程满载", "empty conveyor": "空载输送机",
    # key figures
    "Steady chain speed": "稳态链速", "Steady capacity at the head": "机头稳态运量",
    "Head motor steady power": "机头电机稳态功率", "Tail motor steady power": "机尾电机稳态功率",
    "Head load share": "机头负荷分担", "head / (head + tail)": "机头 / （机头 + 机尾）",
    "Maximum tension": "最大张力", "Minimum tension": "最小张力", "Time to steady state": "达到稳态时间",
    "chain speed within ±2 % of steady": "链速在稳态值 ±2 % 以内",
    "Lowest motor speed after run-up, head / tail": "起动后电机最低转速，机头 / 机尾",
    "after first reaching 95 % of synchronous": "首次达到同步转速 95 % 之后",
    "Peak motor torque, head / tail": "电机峰值转矩，机头 / 机尾", "whole run": "整个运行过程",
    "Steady tension": "稳态张力",
    # checks (afc_studio.evaluate.objectives), as named and lower-cased in verdicts
    "steady chain speed": "稳态链速",
    "Steady capacity": "稳态运量", "steady capacity": "稳态运量",
    "Head motor utilisation": "机头电机负载率", "head motor utilisation": "机头电机负载率",
    "Tail motor utilisation": "机尾电机负载率", "tail motor utilisation": "机尾电机负载率",
    "head load share": "机头负荷分担",
    "Maximum tension safety factor": "最大张力安全系数", "maximum tension safety factor": "最大张力安全系数",
    "Minimum tension while running": "运行中最小张力", "minimum tension while running": "运行中最小张力",
    "time to steady state": "达到稳态时间",
    "Chain fatigue life": "链条疲劳寿命", "chain fatigue life": "链条疲劳寿命",
    "Head motor stability": "机头电机稳定性", "head motor stability": "机头电机稳定性",
    "Tail motor stability": "机尾电机稳定性", "tail motor stability": "机尾电机稳定性",
    "Head coupler heat": "机头偶合器发热", "head coupler heat": "机头偶合器发热",
    "Tail coupler heat": "机尾偶合器发热", "tail coupler heat": "机尾偶合器发热",
    "Spread of the drives' no-load chain speeds": "各驱动空载链速差",
    "spread of the drives' no-load chain speeds": "各驱动空载链速差",
    # table captions
    "Inputs of the project": "项目输入", "Objectives every scenario is checked against": "各工况的校核目标",
    "Preliminary design": "初步设计",
    "Components of the project (the power train simulated below)": "项目部件（下文仿真的动力传动系统）",
    "Definition of the scenario": "工况定义",
    "Origin of the run": "运行来源",
    "Recorded": "记录", "Scenario of the model": "模型的工况", "Duration / samples": "时长 / 样本数",
    "Control volumes": "控制体",
    "The tension of this run is the monitor's estimate from the drive signals measured at the face, not a "
    "simulation of a scenario; its fatigue figures are those of the recorded duty.":
        "本次运行的张力是监测系统根据工作面实测驱动信号得到的估计值，而非某一工况的仿真；其疲劳指标对应所记录的实际工况。",
    "Evaluation against the objectives (a positive margin passes)": "按目标评价（裕量为正即通过）",
    "Key figures of the run": "运行关键指标",
    "Steady figures, tension extremes and evaluation of each scenario": "各工况的稳态指标、张力极值与评价",
    "Steady figures (before any event) and extremes side by side": "稳态指标（任何事件之前）与极值对照",
    "Chain speed and head-entry tension during the start-up all scenarios share, and the maximum "
    "tension along the loop over each whole run.":
        "各工况共同起动阶段的链速与机头入口张力，以及各次运行全程沿链环的最大张力。",
    "entering head": "进入机头", "entering tail": "进入机尾", "leaving head": "离开机头",
    "leaving tail": "离开机尾",
    "upper": "上链", "return": "下链",
    # figures
    "Motor speed, torque and power of both drives; dashed: rated values and breakdown speed.":
        "两套驱动的电机转速、转矩与功率；虚线：额定值与临界转速。",
    "Impeller (solid) and turbine (dashed) speed of the fluid couplers.":
        "液力偶合器泵轮（实线）与涡轮（虚线）转速。",
    "Motor speeds of the rigid drives (no fluid couplers fitted).": "刚性驱动的电机转速（未装液力偶合器）。",
    "Motor speeds of the drives (no fluid couplers fitted).": "各驱动的电机转速（未装液力偶合器）。",
    "Highest, lowest and steady tension of every spring along the loop.":
        "沿链环各弹簧的最大、最小与稳态张力。",
    "Fatigue damage of every volume along the loop and the critical volume's load spectrum.":
        "沿链环各控制体的疲劳损伤及危险控制体的载荷谱。",
    "Motor speed, torque and power of the drive; dashed: rated values and breakdown speed.":
        "驱动的电机转速、转矩与功率；虚线：额定值与临界转速。",
    # the parts of a numbered drive's labels ("Head 2 motor steady power") and other layouts
    "drive": "驱动",
    "motor steady power": "电机稳态功率", "load share": "负荷分担", "motor utilisation": "电机负载率",
    "motor stability": "电机稳定性", "coupler heat": "偶合器发热",
    "[% rated]": "[% 额定]", "head drives / all drives": "机头驱动 / 全部驱动",
    "Return sprocket (tail, no drive): designation": "回程链轮（机尾，无驱动）：型号",
    "Return sprocket: teeth / pitch radius": "回程链轮：齿数 / 节圆半径",
    "Return sprocket: inertia": "回程链轮：转动惯量",
    # drive types: the scenario's coupling row and the drive figures of a run
    "frequency converters (no fluid couplers)": "变频器（无液力偶合器）",
    "CST clutches (no fluid couplers)": "CST 离合器（无液力偶合器）",
    "fluid coupler": "液力偶合器", "rigid": "刚性连接", "frequency converter": "变频器",
    "CST clutch": "CST 离合器", "Head": "机头", "Tail": "机尾",
    "Drive figures of the run (start, energy, peak tension, load share)":
        "运行的驱动指标（起动、能耗、峰值张力、负荷分担）",
    "Start time to 95 % of steady chain speed": "链速达到稳态值 95 % 的起动时间",
    "first sample at 95 % of the steady mean": "首次达到稳态均值 95 % 的时刻",
    "Peak tension before the first event": "首个事件前的峰值张力", "Peak tension": "峰值张力",
    "Energy drawn, head / tail": "耗电量，机头 / 机尾", "Load share, head / tail": "负荷分担，机头 / 机尾",
    "share of the motor power, steady window": "占全部电机功率的份额，稳态窗口",
    "Load share error": "负荷分担偏差",
    "steady mean of the largest deviation from the rated share": "稳态窗口内与额定份额最大偏差的均值",
    PAGE_OF_KEY: "第 {page} 页，共 {total} 页",
    # design section, evaluation and run status
    "Checks of the design and the project's components against the objectives":
        "设计及项目部件按目标的校核",
    "Tail tensioner and strands": "机尾张紧装置与链股",
    "Tension over time and place along the loop (peak per time bin); the tail tensioner's extension "
    "below it when one is fitted.":
        "张力随时间与沿链环位置的分布（每个时间段取峰值）；装有机尾张紧装置时，其下为张紧行程。",
    "N·s/m per t": "N·s/(m·t)",
    "of all drives' power": "占全部驱动功率", "chain never reached a steady speed": "链条未达到稳态速度",
    "Tail slack tension, steady mean": "机尾松边张力，稳态均值",
    "lower of F(n/2), F(n/2+1)": "F(n/2) 与 F(n/2+1) 中较小者",
    "Tensioner stroke used": "张紧装置已用行程", "Peak cylinder pressure": "油缸峰值压力",
    "Strand load share a / b": "链股负荷分担 a / b", "steady window": "稳态窗口",
    "Maximum strand tension": "链股最大张力", "Strand safety factor": "链股安全系数",
    "toward the head": "朝机头", "toward the tail": "朝机尾",
    "no case of the study is feasible": "研究中没有可行的算例",
    "the first value of the study is already feasible": "研究的第一个取值已经可行",
    "head": "机头", "tail": "机尾", "yes": "是", "no": "否",
    # stage 3's details and reasons a check does not apply (afc_studio.evaluate.objectives)
    "the end of the run": "运行结束",
    "a jam is a transient, not a duty that repeats": "卡链是一次瞬态过程，而非重复的工况",
    "the chain never ran at a steady speed": "链条从未以稳态速度运行",
    "breakdown speed": "临界转速", "overloaded": "过载",
    "regenerates: the motor is driven by the others as a generator":
        "再生发电：该电动机被其他驱动拖动，作为发电机运行",
    "stalled: below its breakdown speed": "失速：低于其临界转速",
    # a calibration's screening of its targets (afc_studio.calibrate.independence)
    "refused": "拒绝", "merged": "合并", "no parameter moves it": "没有参数能改变它",
    "zero by slackness: the chain is slack there, whatever the parameters":
        "因松弛而为零：无论参数如何，该处链条都是松弛的",
    # figure lettering (afc_studio.report.figures)
    "time [s]": "时间 [s]", "event": "事件", "{drive} motor trips": "{drive}电动机跳闸",
    "jam at {position:g} m ({run} run)": "卡链：{run} {position:g} m 处",
    "{drive} motor": "{drive}电动机", "{drive} motor (rigid)": "{drive}电动机（刚性连接）",
    "{drive} impeller": "{drive}泵轮", "{drive} turbine": "{drive}涡轮",
    "synchronous": "同步转速", "breakdown": "临界转速", "rated": "额定值",
    "speed [r/min]": "转速 [r/min]", "torque [kN·m]": "转矩 [kN·m]", "power [kW]": "功率 [kW]",
    "Motor speed, torque and power": "电动机转速、转矩与功率", "Fluid coupler speeds": "液力偶合器转速",
    "Drive speeds (no fluid couplers)": "驱动转速（无液力偶合器）", "tension [kN]": "张力 [kN]",
    "Chain tension of the typical volumes": "典型控制体的链条张力",
    "spring j (1 enters the head sprocket, n/2+1 the tail; shaded: loaded upper run)":
        "弹簧 j（1 进入机头链轮，n/2+1 进入机尾链轮；阴影：重载上链）",
    "range over the run": "运行全程范围", "maximum": "最大值", "minimum": "最小值",
    "steady mean {start:.0f}–{end:.0f} s": "稳态均值 {start:.0f}–{end:.0f} s",
    "Tension envelope along the chain loop": "沿链环的张力包络",
    "tension [kN], peak per time bin": "张力 [kN]，每个时间段的峰值", "tail sprocket": "机尾链轮",
    "jam caught": "卡链位置", "place along the loop [m]": "沿链环位置 [m]",
    "Chain tension over time and place (0 = head sprocket, loaded run first)":
        "链条张力随时间与位置的分布（0 = 机头链轮，先重载段）",
    "extension [mm]": "伸出量 [mm]", "Tail tensioner: cylinder extension": "机尾张紧装置：油缸伸出量",
    "chain speed [m/s]": "链速 [m/s]",
    "Mean chain speed during start-up (first {end:g} s)": "起动阶段平均链速（前 {end:g} s）",
    "Tension entering the head sprocket F1 during start-up (first {end:g} s)":
        "起动阶段进入机头链轮的张力 F1（前 {end:g} s）",
    "maximum tension [kN]": "最大张力 [kN]",
    "Maximum tension along the loop over the whole run": "全程沿链环的最大张力",
    "each volume (rainflow)": "各控制体（雨流计数）", "circulation (all links)": "循环（全部链环）",
    "critical volume {element}": "危险控制体 {element}",
    "control volume (1 = head sprocket)": "控制体（1 = 机头链轮）",
    "damage per hour [1/h]": "每小时损伤 [1/h]", "Damage per hour along the loop": "沿链环的每小时损伤",
    "cycles counted": "循环次数", "mean tension [kN]": "平均张力 [kN]", "tension range [kN]": "张力幅 [kN]",
    "Rainflow histogram, volume {element}": "雨流直方图，控制体 {element}",
    # model assumptions
    ASSUMPTIONS_EN[0]: "初步设计：沿上下链按稳态计算，dT/ds = C + μαT，"
                       "取运行阻力 (2)、(3) 与弯曲溜槽的平均弯曲角 (4)；"
                       "驱动分配 (5)–(12) 使恰好一个松边点张力为零；功率 (13) 计入驱动总效率 η。",
    ASSUMPTIONS_EN[1]: "液力偶合器：传递转矩为泵轮转速的 λ(i)·ρ·D⁵·ω²，"
                       "λ(i) 由项目的表格单调插值并按充液率缩放；"
                       "无偶合器时电动机刚性驱动减速器。",
    ASSUMPTIONS_EN[2]: "减速器：各级为刚性，转动惯量折算到输入轴 (33)；"
                       "额定损耗 (1 − η_G)·T_N 的五分之四与传递转矩成正比，"
                       "五分之一作为与转速成正比的空载拖曳（代替 (38) 的粘性阻尼）。",
    ASSUMPTIONS_EN[3]: "链条：链环划分为 n 个固定（欧拉）控制体，"
                       "由只受拉的 Kelvin 弹簧–阻尼器 k = EA/ℓ 相连；"
                       "预紧力作为初始伸长；上下链采用静、滑动系数分开的 Karnopp 摩擦；沿起伏溜槽计入重力；"
                       "物料或按每米恒定载荷（满载或空载）保持，或沿工作面装入并随链条运走（均匀给料或采煤机），按各工况设定。",
    ASSUMPTIONS_EN[4]: "本报告中的所有指标与校核均由各次运行存储的时间序列计算；"
                       "稳态值为首个事件（卡链、跳闸）前 10 s 的均值，"
                       "否则为最后 10 s 的均值。",
    SIMPLIFIED_MOTOR_EN: "电动机：简化样本模型 (18)–(27)，临界转差以下用 Kloss 公式，"
                         "起动时临界点向堵转线性移动（集肤效应），"
                         "按样本的额定、最大与起动转矩拟合；仅计机械转速，电网为理想刚性。",
    DQ_MOTOR_EN: "电动机：鼠笼电动机在静止坐标系下的双轴（dq）模型 (14)–(17)，等效电路取自项目或由铭牌估算；"
                 "电网电压按工况设定（含电压跌落）。",
}

# (pattern, template): the groups of a match are translated, then put into the template.
PATTERNS: dict[str, list[tuple[re.Pattern[str], str]]] = {
    CHINESE: [
        (re.compile(r"^Table (\S+) — (.+)$", re.S), "表 {0} — {1}"),
        (re.compile(r"^[Hh]ead (\d+) (.+)$"), "机头 {0!r} {1}"),
        (re.compile(r"^[Tt]ail (\d+) (.+)$"), "机尾 {0!r} {1}"),
        (re.compile(r"^Motor switch-on, (.+)$"), "电机合闸时刻，{0!r}"),
        (re.compile(r"^Lowest motor speed after run-up, (.+)$"), "起动后电机最低转速，{0!r}"),
        (re.compile(r"^Peak motor torque, (.+)$"), "电机峰值转矩，{0!r}"),
        (re.compile(r"^Motor speed, torque and power of all (\d+) drives; dashed: rated values and "
                    r"breakdown speed\.$"), "{0!r} 套驱动的电机转速、转矩与功率；虚线：额定值与临界转速。"),
        (re.compile(r"^Energy drawn, (.+)$"), "耗电量，{0!r}"),
        (re.compile(r"^Load share, (.+)$"), "负荷分担，{0!r}"),
        (re.compile(r"^up to the first event at t = (.+) s$"), "至首个事件（t = {0!r} s）"),
        (re.compile(r"^at t = (.+) s$"), "t = {0!r} s 时"),
        (re.compile(r"^from the supply over the run; total (.+) kWh$"), "运行全程取自电网；合计 {0!r} kWh"),
        (re.compile(r"^Head (\d+)$"), "机头 {0!r}"),
        (re.compile(r"^Tail (\d+)$"), "机尾 {0!r}"),
        # a conveyor of mixed drive types: "Head: frequency converter; Tail: fluid coupler"
        (re.compile(r"^(.+?): (fluid coupler|rigid|frequency converter|CST clutch)(; .+)?$"), "{0}：{1}{2}"),
        (re.compile(r"^; fails: (.+)$"), "；未通过：{0!l}"),
        (re.compile(r"^; (.+)$"), "；{0}"),
        (re.compile(r"^Figure (\S+) — (.+)$", re.S), "图 {0} — {1}"),
        (re.compile(r"^Scenario “(.+)”$"), "工况“{0!r}”"),
        (re.compile(r"^Monitor recording “(.+)”$"), "监测记录“{0!r}”"),
        (re.compile(r"^Stored run “(.+)”$"), "已存储的运行“{0!r}”"),
        (re.compile(r"^Evaluation: (.+)$"), "评价：{0}"),
        (re.compile(r"^All (\d+) checks pass\.$"), "全部 {0!r} 项校核通过。"),
        (re.compile(r"^(\d+) of (\d+) checks pass; fails: (.+)\.$"),
         "{1!r} 项中 {0!r} 项通过；未通过：{2!l}。"),
        (re.compile(r"^(\d+) of (\d+) pass(; fails: (.+))?$"), "{1!r} 项中 {0!r} 项通过{2}"),
        (re.compile(r"^Power-train design and dynamic analysis of the (.+) armored face conveyor$"),
         "{0!r} 刮板输送机动力传动系统设计与动力学分析"),
        (re.compile(r"^Steady tension (F\d+) \((.+)\)$"), "稳态张力 {0!r}（{1}）"),
        (re.compile(r"^mean over (.+)$"), "{0!r} 内的平均值"),
        (re.compile(r"^(.+) % of rated$"), "额定值的 {0!r} %"),
        (re.compile(r"^Tensions of the typical springs (.+)$"), "典型弹簧的张力 {0!r}"),
        (re.compile(r"^Installed / demanded power \(required ≥ (.+)\)$"), "装机 / 需求功率（要求 ≥ {0!r}）"),
        (re.compile(r"^(upper|return) run at (.+) m from the head, at (.+) s, stopping force (.+) kN$"),
         "{0}距机头 {1!r} m 处，{2!r} s 时，阻挡力 {3!r} kN"),
        # the evaluation's limits and details (afc_studio.evaluate.objectives)
        (re.compile(r"^(\d+) checks? of the design fails?: (.+)\.$"), "设计有 {0!r} 项校核未通过：{1!l}。"),
        (re.compile(r"^Steady-state design by the closed forms \(1\)–\(13\) of the method, at the target "
                    r"chain "
                    r"speed (\S+) m/s; equation numbers refer to Nie et al\. \(2015\)\.$"),
         "按该方法的闭式解 (1)–(13) 进行稳态设计，目标链速 {0!r} m/s；公式编号见 Nie 等 (2015)。"),
        (re.compile(r"^The preliminary design cannot be computed: (.+)$", re.S), "无法计算初步设计：{0!r}"),
        (re.compile(r"^(.+) kN at element (\d+), t = (.+) s; breaking force (.+) kN$"),
         "{0!r} kN，位于控制体 {1!r}，t = {2!r} s；破断力 {3!r} kN"),
        (re.compile(r"^strand (\w) (.+) kN at element (\d+), t = (.+) s; "
                    r"one strand's breaking force (.+) kN$"),
         "链股 {0!r} {1!r} kN，位于控制体 {2!r}，t = {3!r} s；单股破断力 {4!r} kN"),
        (re.compile(r"^element (\d+), t = (\S+) s \(from the end of run-up at (\S+) s until (.+)\)$"),
         "控制体 {0!r}，t = {1!r} s（自 {2!r} s 起动结束起，直至{3}）"),
        (re.compile(r"^the jam catches the chain at (\S+) s$"), "卡链于 {0!r} s 卡住链条"),
        (re.compile(r"^the chain stops at (\S+) s$"), "链条于 {0!r} s 停止"),
        (re.compile(r"^the chain stopped at (\S+) s, before it ran steadily$"),
         "链条未及稳定运行，已于 {0!r} s 停止"),
        (re.compile(r"^the run ended at (\S+) s, before the chain ran steadily$"),
         "链条未及稳定运行，运行已于 {0!r} s 结束"),
        (re.compile(r"^the run is fed (\S+) t/h, less than the required capacity: it shows its feed, not the "
                    r"conveyor's capacity$"),
         "本次运行给料 {0!r} t/h，低于要求运量：它反映的是给料量，而非输送机的运量"),
        (re.compile(r"^motor speed at the end of the jam; lowest once run up (\S+) r/min$"),
         "卡链结束时的电机转速；起动后最低 {0!r} r/min"),
        (re.compile(r"^(\S+) MJ of slip heat from the jam at (\S+) s into (\S+) kg of fill(; .+)?$"),
         "自 {1!r} s 卡链起，{0!r} MJ 滑差热进入 {2!r} kg 工作液{3}"),
        (re.compile(r"^the fusible plug would blow at about (\S+) s$"), "易熔塞约在 {0!r} s 熔断"),
        (re.compile(r"^Not applicable to this run: (.+)\.$"), "不适用于本次运行：{0!l}。"),
        (re.compile(r"^Miner's rule, worst at element (\d+), if the (\S+) s duty repeats$"),
         "Miner 准则，最不利为控制体 {0!r}，按 {1!r} s 工况重复计"),
        (re.compile(r"^> (\S+) kN \(else slack chain\)$"), "> {0!r} kN（否则链条松弛）"),
        (re.compile(r"^≤ (\S+) % of rated$"), "≤ 额定值的 {0!r} %"),
        (re.compile(r"^power ratio K = (\S+)$"), "功率比 K = {0!r}"),
        (re.compile(r"^safety factor (\S+) on one strand's breaking force$"), "按单股破断力的安全系数 {0!r}"),
        (re.compile(r"^extension (\S+) mm$"), "伸出量 {0!r} mm"),
        (re.compile(r"^F(\d+) at t = (\S+) s$"), "F{0!r}，t = {1!r} s"),
        (re.compile(r"^Method: (.+)$", re.S), "方法：{0!r}"),
        # a calibration's warnings (afc_studio.calibrate.report), an optimisation's messages
        (re.compile(r"^(.+): the model misses its target by (\S+) tolerances$"),
         "{0!r}：模型偏离目标 {1!r} 个容差"),
        (re.compile(r"^(\S+) = (\S+) sits on its lower bound$"), "{0!r} = {1!r} 位于其下界"),
        (re.compile(r"^(\S+) = (\S+) sits on its upper bound$"), "{0!r} = {1!r} 位于其上界"),
        (re.compile(r"^(\S+) = (\S+) sits on its lower bound (\S+): a model mismatch, not a fitted "
                    r"value(; .+)?$"),
         "{0!r} = {1!r} 位于其下界 {2!r}：这是模型失配，并非拟合值{3}"),
        (re.compile(r"^(\S+) = (\S+) sits on its upper bound (\S+): a model mismatch, not a fitted "
                    r"value(; .+)?$"),
         "{0!r} = {1!r} 位于其上界 {2!r}：这是模型失配，并非拟合值{3}"),
        (re.compile(r"^the targets want (\S+), so the bound would have to move to it$"),
         "目标要求 {0!r}，边界须移到该值"),
        (re.compile(r"^(\S+): not identifiable, no target responds to it$"),
         "{0!r}：不可辨识，没有目标对它有响应"),
        (re.compile(r"^not identifiable together \(near-singular Jacobian\): (.+) — the targets fix only a "
                    r"combination of them$", re.S),
         "无法分别辨识（雅可比矩阵接近奇异）：{0!r} — 目标只确定了它们的某种组合"),
        (re.compile(r"^(\d+) independent targets for (\d+) parameters \((-?\d+) degrees of freedom\): "
                    r"the fit reproduces its targets and proves nothing beyond them$"),
         "{0!r} 个独立目标对应 {1!r} 个参数（自由度 {2!r}）：拟合只是复现了这些目标，除此之外什么也证明不了"),
        # a screened target: "F_10 at 200 kN: merged, moves with 'F_10 at 190 kN' …"
        (re.compile(r"^(.+?): (refused|merged), (.+)$", re.S), "{0!r}：{1}，{2}"),
        (re.compile(r"^capacity = 3\.6·m_b·v in the model: it repeats the chain speed '(.+)'$"),
         "模型中运量 = 3.6·m_b·v：它重复了链速“{0!r}”"),
        (re.compile(r"^equal to '(.+)' by the symmetry of the drives \(the same parts\)$"),
         "因驱动对称（部件相同）而等于“{0!r}”"),
        (re.compile(r"^'(.+)' = '(.+)' \+ (\S+) kN while the loop is taut \(its mean tension is the "
                    r"pretension\): one figure measured twice$"),
         "链环张紧时“{0!r}” = “{1!r}” + {2!r} kN（其平均张力即预紧力）：同一指标测了两次"),
        (re.compile(r"^moves with '(.+)' in proportion to every parameter: one figure's worth$"),
         "随每个参数与“{0!r}”成比例变化：只相当于一个指标"),
        (re.compile(r"^(\S+): not identifiable, its standard error (\S+) exceeds its bound range (\S+)$"),
         "{0!r}：不可辨识，其标准误差 {1!r} 超过其取值范围 {2!r}"),
        (re.compile(r"^feasible edge between (\S+) and (\S+)$"), "可行边界位于 {0!r} 与 {1!r} 之间"),
        (re.compile(r"^(\S+) = (\S+): the case failed$"), "{0!r} = {1!r}：该算例失败"),
        (re.compile(r"^(.+) — (.+)$", re.S), "{0} — {1}"),
        (re.compile(r"^(.+) \((.+)\)$", re.S), "{0}（{1}）"),
    ],
}
CATALOGS = {CHINESE: ZH_CN}
SHARED_CONTEXTS = ("fields", "design")
"""The contexts of the interface's translations (resources/translations) the report uses."""


@cache
def interface_catalog(language: str) -> dict[str, str]:
    """Source → translation of the finished messages of :data:`SHARED_CONTEXTS` in the Qt
    translation source of ``language`` (empty when there is none)."""
    path = paths.resources_dir() / "translations" / f"afc_studio_{language}.ts"
    if not path.is_file():
        return {}
    found: dict[str, str] = {}
    for context in ET.parse(path).getroot().iter("context"):
        if context.findtext("name") not in SHARED_CONTEXTS:
            continue
        for message in context.iter("message"):
            source, translation = message.findtext("source"), message.find("translation")
            if source and translation is not None and translation.text and \
                    translation.get("type") not in ("unfinished", "obsolete", "vanished"):
                found.setdefault(source, translation.text)
    return found


@cache
def catalog_of(language: str) -> dict[str, str]:
    """The whole catalog of ``language``: the report's own entries over the interface's."""
    own = CATALOGS.get(language)
    return {} if own is None else {**interface_catalog(language), **own}


def translator(language: str) -> Callable[[str], str]:
    """The function that translates one report string into ``language`` (English: itself)."""
    if language not in CATALOGS:
        return lambda text: text
    catalog = catalog_of(language)
    patterns = PATTERNS.get(language, [])

    def translate(text: str) -> str:
        if text in catalog:
            return catalog[text]
        for pattern, template in patterns:
            match = pattern.match(text)
            if match is None:
                continue
            # {k} is a part to translate, {k!r} one kept as it is (a number, a name), {k!l}
            # a comma-separated list whose items are translated.
            parts = [g or "" for g in match.groups()]
            out = re.sub(r"\{(\d+)(![rl])?\}",
                         lambda m, parts=parts: _part(parts[int(m[1])], m[2], translate), template)
            if out != text:
                return out
        return text

    return translate


def page_of(language: str, page: int, total: int) -> str:
    """The footer's page number: ``Page 3 of 12``."""
    return translator(language)(PAGE_OF_KEY).format(page=page, total=total)


def _part(text: str, how: str | None, translate: Callable[[str], str]) -> str:
    if not text or how == "!r":
        return text
    if how == "!l":
        return "、".join(_item(item.strip(), translate) for item in text.split(","))
    return translate(text)


def _item(text: str, translate: Callable[[str], str]) -> str:
    """An item of a lower-cased list of names ("chain static safety factor"), translated as
    itself or as its capitalised name."""
    translated = translate(text)
    return translate(text.capitalize()) if translated == text else translated


def translate_report(report: Report, language: str) -> Report:
    """``report`` with its words in ``language`` (English: itself, unchanged)."""
    from afc_studio.report.content import FigureBlock, Paragraph, Table
    from afc_studio.report.figures import in_language

    if language not in CATALOGS:
        return report
    tr = translator(language)
    sections = []
    for section in report.sections:
        blocks = []
        for block in section.blocks:
            if isinstance(block, Paragraph):
                blocks.append(block if block.verbatim else replace(block, text=tr(block.text)))
            elif isinstance(block, Table):
                blocks.append(replace(block, columns=[tr(c) for c in block.columns],
                                      rows=[[tr(c) for c in row] for row in block.rows],
                                      caption=tr(block.caption)))
            elif isinstance(block, FigureBlock):
                blocks.append(replace(block, caption=tr(block.caption),
                                      make=lambda make=block.make: in_language(tr, make)))
        sections.append(replace(section, title=tr(section.title), blocks=blocks))
    return replace(
        report, subtitle=tr(report.subtitle), sections=sections, language=language,
        # Values are the user's names; only the fixed "none" text is looked up whole.
        title_block=[(tr(label), CATALOGS[language].get(value, value))
                     for label, value in report.title_block],
        header_right=tr(report.header_right),
    )
