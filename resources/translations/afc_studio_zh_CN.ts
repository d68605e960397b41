<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="zh_CN">
  <context>
    <name>CalibratePage</name>
    <message>
      <source>Converged</source>
      <translation>已收敛</translation>
    </message>
    <message>
      <source>Stopped at the most iterations allowed</source>
      <translation>已达到最大迭代次数而停止</translation>
    </message>
    <message>
      <source>Cancelled: the best point found is kept</source>
      <translation>已取消：保留找到的最佳点</translation>
    </message>
    <message>
      <source>Not converged: the best point found is kept</source>
      <translation>未收敛：保留找到的最佳点</translation>
    </message>
    <message>
      <source>Calibrate — AFC Studio</source>
      <translation>标定 — AFC Studio</translation>
    </message>
    <message>
      <source>Undo</source>
      <translation>撤销</translation>
    </message>
    <message>
      <source>Redo</source>
      <translation>重做</translation>
    </message>
    <message>
      <source>Calibrations kept in the project: choose one to open it</source>
      <translation>项目中保存的标定：选择一个以打开</translation>
    </message>
    <message>
      <source>New</source>
      <translation>新建</translation>
    </message>
    <message>
      <source>Start an empty calibration</source>
      <translation>新建一个空标定</translation>
    </message>
    <message>
      <source>What is fitted to what, and why</source>
      <translation>拟合什么、依据什么、为什么</translation>
    </message>
    <message>
      <source>Calibration</source>
      <translation>标定</translation>
    </message>
    <message>
      <source>Name</source>
      <translation>名称</translation>
    </message>
    <message>
      <source>Description</source>
      <translation>说明</translation>
    </message>
    <message>
      <source>Parameters to fit</source>
      <translation>待拟合参数</translation>
    </message>
    <message>
      <source>Add parameter…</source>
      <translation>添加参数…</translation>
    </message>
    <message>
      <source>Remove</source>
      <translation>移除</translation>
    </message>
    <message>
      <source>Targets</source>
      <translation>目标</translation>
    </message>
    <message>
      <source>Add target figure…</source>
      <translation>添加目标指标…</translation>
    </message>
    <message>
      <source>Import measured CSV…</source>
      <translation>导入实测 CSV…</translation>
    </message>
    <message>
      <source>Run</source>
      <translation>运行</translation>
    </message>
    <message>
      <source>Cancel</source>
      <translation>取消</translation>
    </message>
    <message>
      <source>The fit stops after this many iterations</source>
      <translation>拟合在此迭代次数后停止</translation>
    </message>
    <message>
      <source>Apply to project</source>
      <translation>应用到项目</translation>
    </message>
    <message>
      <source>Write the fitted values into the project (undoable)</source>
      <translation>将拟合值写入项目（可撤销）</translation>
    </message>
    <message>
      <source>Save calibration in project</source>
      <translation>在项目中保存标定</translation>
    </message>
    <message>
      <source>Keep this calibration (and its last result) in the project file</source>
      <translation>将此标定（及其最近结果）保存在项目文件中</translation>
    </message>
    <message>
      <source>Add parameters and targets, then Run.</source>
      <translation>添加参数和目标，然后运行。</translation>
    </message>
    <message>
      <source>Iterations at most</source>
      <translation>最大迭代次数</translation>
    </message>
    <message>
      <source>Iterations (cost ½ Σ (residual / tolerance)²)</source>
      <translation>迭代（代价 ½ Σ (残差 / 容差)²）</translation>
    </message>
    <message>
      <source>The project changed since the fitted values were applied.</source>
      <translation>应用拟合值之后项目已更改。</translation>
    </message>
    <message>
      <source>Cannot run: {message}</source>
      <translation>无法运行：{message}</translation>
    </message>
    <message>
      <source>Fitting: each iteration runs every scenario the targets name…</source>
      <translation>拟合中：每次迭代运行目标涉及的所有工况…</translation>
    </message>
    <message>
      <source>Iteration {i}: cost {cost:.4g} after {runs} engine runs, {t:.0f} s</source>
      <translation>第 {i} 次迭代：代价 {cost:.4g}，已运行 {runs} 次仿真，{t:.0f} s</translation>
    </message>
    <message>
      <source>{what}: cost {cost:.4g}, {runs} engine runs, {t:.0f} s.</source>
      <translation>{what}：代价 {cost:.4g}，{runs} 次仿真，{t:.0f} s。</translation>
    </message>
    <message>
      <source>The fit failed: {message}</source>
      <translation>拟合失败：{message}</translation>
    </message>
    <message>
      <source>Apply calibration {name}</source>
      <translation>应用标定 {name}</translation>
    </message>
    <message>
      <source>The fitted values are in the project (Edit ▸ Undo takes them back).</source>
      <translation>拟合值已写入项目（编辑 ▸ 撤销可还原）。</translation>
    </message>
    <message>
      <source>Cannot save: {message}</source>
      <translation>无法保存：{message}</translation>
    </message>
    <message>
      <source>Save calibration {name}</source>
      <translation>保存标定 {name}</translation>
    </message>
    <message>
      <source>Calibration {name} is kept in the project.</source>
      <translation>标定 {name} 已保存在项目中。</translation>
    </message>
  </context>
  <context>
    <name>CatalogTools</name>
    <message>
      <source>Catalog unavailable</source>
      <translation>部件库不可用</translation>
    </message>
    <message>
      <source>Save design as scheme</source>
      <translation>将设计保存为方案</translation>
    </message>
    <message>
      <source>Scheme name:</source>
      <translation>方案名称：</translation>
    </message>
    <message>
      <source>Cannot save the scheme</source>
      <translation>无法保存方案</translation>
    </message>
    <message>
      <source>Saved scheme {name} with {count} key figures</source>
      <translation>已保存方案 {name}，含 {count} 项关键指标</translation>
    </message>
    <message>
      <source>A scheme called {name} exists. Replace it?</source>
      <translation>已存在名为 {name} 的方案。是否替换？</translation>
    </message>
  </context>
  <context>
    <name>CatalogWindow</name>
    <message>
      <source>Motors</source>
      <translation>电动机</translation>
    </message>
    <message>
      <source>Fluid couplers</source>
      <translation>液力偶合器</translation>
    </message>
    <message>
      <source>Gearboxes</source>
      <translation>减速器</translation>
    </message>
    <message>
      <source>Chains</source>
      <translation>链条</translation>
    </message>
    <message>
      <source>Chain steel grades</source>
      <translation>链条钢材等级</translation>
    </message>
    <message>
      <source>Sprockets</source>
      <translation>链轮</translation>
    </message>
    <message>
      <source>Reference conveyors</source>
      <translation>参考输送机</translation>
    </message>
    <message>
      <source>Design schemes</source>
      <translation>设计方案</translation>
    </message>
    <message>
      <source>Frequency converters</source>
      <translation>变频器</translation>
    </message>
    <message>
      <source>CST gearboxes</source>
      <translation>CST 可控启动传动装置</translation>
    </message>
    <message>
      <source>Tensioners</source>
      <translation>张紧装置</translation>
    </message>
    <message>
      <source>AFC Studio — Component catalog</source>
      <translation>AFC Studio — 部件库</translation>
    </message>
    <message>
      <source>Filter rows by name</source>
      <translation>按名称筛选</translation>
    </message>
    <message>
      <source>Add…</source>
      <translation>添加…</translation>
    </message>
    <message>
      <source>Edit…</source>
      <translation>编辑…</translation>
    </message>
    <message>
      <source>Delete</source>
      <translation>删除</translation>
    </message>
    <message>
      <source>Import CSV…</source>
      <translation>导入 CSV…</translation>
    </message>
    <message>
      <source>Export CSV…</source>
      <translation>导出 CSV…</translation>
    </message>
    <message>
      <source>Catalog file: {path}</source>
      <translation>部件库文件：{path}</translation>
    </message>
    <message>
      <source>Delete from the catalog</source>
      <translation>从部件库删除</translation>
    </message>
    <message>
      <source>Delete {name} from {kind}?</source>
      <translation>是否从{kind}中删除 {name}？</translation>
    </message>
    <message>
      <source>Import: {kind}</source>
      <translation>导入：{kind}</translation>
    </message>
    <message>
      <source>Import failed: nothing was changed</source>
      <translation>导入失败：未做任何更改</translation>
    </message>
    <message>
      <source>Imported {file}: {added} added, {updated} replaced, {unchanged} unchanged.</source>
      <translation>已导入 {file}：新增 {added} 条，替换 {updated} 条，未变 {unchanged} 条。</translation>
    </message>
    <message>
      <source>Export: {kind}</source>
      <translation>导出：{kind}</translation>
    </message>
    <message>
      <source>Export failed</source>
      <translation>导出失败</translation>
    </message>
    <message>
      <source>Exported {count} rows to {path}.</source>
      <translation>已将 {count} 行导出到 {path}。</translation>
    </message>
  </context>
  <context>
    <name>DqCircuitPanel</name>
    <message>
      <source>{0} motor: dq equivalent circuit</source>
      <translation>{0}电动机：dq 等效电路</translation>
    </message>
    <message>
      <source>Circuit parameter (per phase, star)</source>
      <translation>电路参数（每相，星形接法）</translation>
    </message>
    <message>
      <source>Estimate</source>
      <translation>估算值</translation>
    </message>
    <message>
      <source>Unit</source>
      <translation>单位</translation>
    </message>
    <message>
      <source>My circuit (edit to change the run)</source>
      <translation>自定义电路（修改后用于运行）</translation>
    </message>
    <message>
      <source>Figure</source>
      <translation>指标</translation>
    </message>
    <message>
      <source>Circuit</source>
      <translation>电路</translation>
    </message>
    <message>
      <source>Nameplate</source>
      <translation>铭牌</translation>
    </message>
    <message>
      <source>Deviation</source>
      <translation>偏差</translation>
    </message>
    <message>
      <source>Use the estimate as my circuit</source>
      <translation>将估算值作为自定义电路</translation>
    </message>
    <message>
      <source>Store the estimated circuit in the project so its values can be edited (undoable)</source>
      <translation>将估算的电路存入项目以便编辑其数值（可撤销）</translation>
    </message>
    <message>
      <source>Back to the estimate</source>
      <translation>恢复为估算值</translation>
    </message>
    <message>
      <source>Discard my circuit: the run estimates it from the nameplate again (undoable)</source>
      <translation>放弃自定义电路：运行时重新按铭牌估算（可撤销）</translation>
    </message>
    <message>
      <source>Steady torque–speed curve</source>
      <translation>稳态转矩–转速曲线</translation>
    </message>
    <message>
      <source>Torque</source>
      <translation>转矩</translation>
    </message>
    <message>
      <source>Motor speed</source>
      <translation>电动机转速</translation>
    </message>
    <message>
      <source>simplified (catalog curve)</source>
      <translation>简化模型（产品样本曲线）</translation>
    </message>
    <message>
      <source>dq circuit, steady state</source>
      <translation>dq 电路，稳态</translation>
    </message>
    <message>
      <source>nameplate: starting, rated torque</source>
      <translation>铭牌：起动转矩、额定转矩</translation>
    </message>
    <message>
      <source>dq circuit from the estimate</source>
      <translation>采用估算的 dq 电路</translation>
    </message>
    <message>
      <source>dq circuit back to the estimate</source>
      <translation>dq 电路恢复为估算值</translation>
    </message>
    <message>
      <source>Your circuit is used for the run. Its figures below are compared with the nameplate.</source>
      <translation>运行采用您的电路。下列指标与铭牌数据进行比较。</translation>
    </message>
    <message>
      <source>No circuit given: the run uses this estimate, fitted to the nameplate's rated, breakdown and starting torque and power factor. Use it as your circuit to edit it.</source>
      <translation>未给出电路：运行采用此估算值，它按铭牌的额定转矩、最大转矩、起动转矩和功率因数拟合。将其设为自定义电路即可编辑。</translation>
    </message>
    <message>
      <source>The circuit cannot be estimated from this nameplate: {0}</source>
      <translation>无法根据此铭牌估算电路：{0}</translation>
    </message>
    <message>
      <source>Rated torque (kN·m)</source>
      <translation>额定转矩 (kN·m)</translation>
    </message>
    <message>
      <source>Breakdown torque (kN·m)</source>
      <translation>最大转矩 (kN·m)</translation>
    </message>
    <message>
      <source>Starting torque (kN·m)</source>
      <translation>起动转矩 (kN·m)</translation>
    </message>
    <message>
      <source>Power factor at rated speed</source>
      <translation>额定转速下的功率因数</translation>
    </message>
  </context>
  <context>
    <name>DriveLayoutEditor</name>
    <message>
      <source>The head drives together take K/(1 + K) of the power and the tail drives 1/(1 + K) (all of it without tail drives). Within an end the drives share equally, unless every drive at that end gives its share of the end (the shares summing to 1).</source>
      <translation>机头各驱动合计承担总功率的 K/(1 + K)，机尾各驱动承担 1/(1 + K)（无机尾驱动时全部由机头承担）。同一端的驱动平均分担，除非该端每个驱动都给出其在本端的份额（各份额之和为 1）。</translation>
    </message>
    <message>
      <source>Drive</source>
      <translation>驱动</translation>
    </message>
    <message>
      <source>Design share (%)</source>
      <translation>设计分担 (%)</translation>
    </message>
    <message>
      <source>Power (kW)</source>
      <translation>功率 (kW)</translation>
    </message>
    <message>
      <source>End share</source>
      <translation>本端份额</translation>
    </message>
    <message>
      <source>Motor</source>
      <translation>电动机</translation>
    </message>
    <message>
      <source>Coupler</source>
      <translation>液力偶合器</translation>
    </message>
    <message>
      <source>Gearbox</source>
      <translation>减速器</translation>
    </message>
    <message>
      <source>Sprocket (one per end)</source>
      <translation>链轮（每端一个）</translation>
    </message>
    <message>
      <source>motor</source>
      <translation>电动机</translation>
    </message>
    <message>
      <source>coupler</source>
      <translation>液力偶合器</translation>
    </message>
    <message>
      <source>gearbox</source>
      <translation>减速器</translation>
    </message>
    <message>
      <source>sprocket</source>
      <translation>链轮</translation>
    </message>
    <message>
      <source>the catalog has no motor at {voltage:g} V; the project's {layout} is kept</source>
      <translation>部件库中没有 {voltage:g} V 的电动机；保留项目的 {layout}</translation>
    </message>
    <message>
      <source>even {layout} needs {need:.0f} kW per drive, more than the largest {largest:g} kW motor at {voltage:g} V</source>
      <translation>即使 {layout} 每台驱动也需 {need:.0f} kW，超过 {voltage:g} V 最大电动机的 {largest:g} kW</translation>
    </message>
    <message>
      <source>{limit:g} kW (the largest {voltage:g} V motor in the catalog)</source>
      <translation>{limit:g} kW（部件库中最大的 {voltage:g} V 电动机）</translation>
    </message>
    <message>
      <source>{limit:g} kW (the most proposed on one drive)</source>
      <translation>{limit:g} kW（单驱动建议的上限）</translation>
    </message>
    <message>
      <source>at most {need:.0f} kW per drive (demand × margin), within {limit}</source>
      <translation>每台驱动至多 {need:.0f} kW（需用功率 × 裕量），不超过 {limit}</translation>
    </message>
    <message>
      <source>; {layout} would need {need:.0f} kW per drive &gt; {limit}</source>
      <translation>；{layout} 每台驱动需 {need:.0f} kW &gt; {limit}</translation>
    </message>
    <message>
      <source>Drive layout</source>
      <translation>驱动布置</translation>
    </message>
    <message>
      <source>Apply proposed layout</source>
      <translation>采用建议的布置</translation>
    </message>
    <message>
      <source>Give the project the layout the design's power calls for, with equal drives (K = drives at the head / at the tail), keeping each drive's parts (undoable)</source>
      <translation>按设计功率所需的布置修改项目，各驱动功率相同（K = 机头驱动数 / 机尾驱动数），保留各驱动的部件（可撤销）</translation>
    </message>
    <message>
      <source>Set the power ratio K to the drives at the head / the drives at the tail and share each end equally, so every drive takes the same power (one motor type on the face)</source>
      <translation>把功率比 K 设为机头驱动数 / 机尾驱动数，并在每端平均分担，使每个驱动承担相同功率（工作面使用同一种电动机）</translation>
    </message>
    <message>
      <source>Drives at the head + at the tail</source>
      <translation>机头驱动数 + 机尾驱动数</translation>
    </message>
    <message>
      <source>This drive's share of its end's power, 0 to 1; empty = equal shares</source>
      <translation>该驱动在本端功率中的份额，0 至 1；空 = 平均分担</translation>
    </message>
    <message>
      <source>This drive's part of the design's power demand</source>
      <translation>该驱动承担的设计需求功率</translation>
    </message>
    <message>
      <source>Return sprocket at the tail (an idler: no tail drive)</source>
      <translation>机尾改向链轮（从动轮：无机尾驱动）</translation>
    </message>
    <message>
      <source>{n} at the head, none at the tail</source>
      <translation>机头 {n} 台，机尾无</translation>
    </message>
    <message>
      <source>{h} at the head, {t} at the tail</source>
      <translation>机头 {h} 台，机尾 {t} 台</translation>
    </message>
    <message>
      <source>Drive layout {layout}</source>
      <translation>驱动布置 {layout}</translation>
    </message>
    <message>
      <source>The drives of the new layout are copies of the old ones: no selection ({error})</source>
      <translation>新布置的驱动是原驱动的副本：无法选型（{error}）</translation>
    </message>
    <message>
      <source>Equal power per drive</source>
      <translation>各驱动功率相同</translation>
    </message>
    <message>
      <source>No layout proposed: {error}</source>
      <translation>无建议布置：{error}</translation>
    </message>
    <message>
      <source>Proposed for the power: {layout} ({reason})</source>
      <translation>按功率建议：{layout}（{reason}）</translation>
    </message>
    <message>
      <source>Apply the proposed layout {layout}</source>
      <translation>采用建议的布置 {layout}</translation>
    </message>
    <message>
      <source>Equal power per drive (K = {k})</source>
      <translation>各驱动功率相同（K = {k}）</translation>
    </message>
    <message>
      <source>{name} (same shaft)</source>
      <translation>{name}（同轴）</translation>
    </message>
    <message>
      <source>{name}: this drive's {part} in the project; choose another from the catalog to use it (undoable)</source>
      <translation>{name}：项目中该驱动的{part}；从部件库选择另一个即可替换（可撤销）</translation>
    </message>
    <message>
      <source>{drive} {part}: {name}</source>
      <translation>{drive}{part}：{name}</translation>
    </message>
    <message>
      <source>Share of its end = {text}: {problem}</source>
      <translation>本端份额 = {text}：{problem}</translation>
    </message>
    <message>
      <source>Share of {drive}</source>
      <translation>{drive}的份额</translation>
    </message>
  </context>
  <context>
    <name>EngineWarmer</name>
    <message>
      <source>Preparing the simulation engine (compiled once, in the background)…</source>
      <translation>正在准备仿真引擎（仅编译一次，在后台进行）…</translation>
    </message>
    <message>
      <source>The simulation engine is ready.</source>
      <translation>仿真引擎已就绪。</translation>
    </message>
  </context>
  <context>
    <name>Exports</name>
    <message>
      <source>Export run</source>
      <translation>导出运行结果</translation>
    </message>
    <message>
      <source>Run a scenario first (stage 2).</source>
      <translation>请先运行一个工况（阶段 2）。</translation>
    </message>
    <message>
      <source>Time series (*.csv);;MATLAB (*.mat);;Summary with evaluation (*.json);;Excel workbook: summary, checks, time series (*.xlsx)</source>
      <translation>时间序列 (*.csv);;MATLAB (*.mat);;含评价的摘要 (*.json);;Excel 工作簿：摘要、校核、时间序列 (*.xlsx)</translation>
    </message>
    <message>
      <source>Export failed</source>
      <translation>导出失败</translation>
    </message>
    <message>
      <source>Exported {path}</source>
      <translation>已导出 {path}</translation>
    </message>
    <message>
      <source>Export design</source>
      <translation>导出设计</translation>
    </message>
    <message>
      <source>Excel workbook (*.xlsx)</source>
      <translation>Excel 工作簿 (*.xlsx)</translation>
    </message>
    <message>
      <source>Excel workbook (*.xlsx);;CSV table (*.csv)</source>
      <translation>Excel 工作簿 (*.xlsx);;CSV 表格 (*.csv)</translation>
    </message>
    <message>
      <source>A report is being written; wait for it first.</source>
      <translation>正在生成报告，请稍候。</translation>
    </message>
    <message>
      <source>Write report</source>
      <translation>生成报告</translation>
    </message>
    <message>
      <source>Writing the report…</source>
      <translation>正在生成报告…</translation>
    </message>
    <message>
      <source>Writing the report: {step}</source>
      <translation>正在生成报告：{step}</translation>
    </message>
    <message>
      <source>Wrote {path}</source>
      <translation>已写入 {path}</translation>
    </message>
    <message>
      <source>Report failed</source>
      <translation>报告生成失败</translation>
    </message>
  </context>
  <context>
    <name>FatiguePanel</name>
    <message>
      <source>Chain fatigue (rainflow counting, Miner's rule)</source>
      <translation>链条疲劳（雨流计数，Miner 准则）</translation>
    </message>
    <message>
      <source>No run evaluated yet.</source>
      <translation>尚未评价任何运行。</translation>
    </message>
    <message>
      <source>Damage per hour along the loop</source>
      <translation>沿链环的每小时损伤</translation>
    </message>
    <message>
      <source>Control volume (1 = head sprocket)</source>
      <translation>控制体（1 = 机头链轮）</translation>
    </message>
    <message>
      <source>Damage per hour</source>
      <translation>每小时损伤</translation>
    </message>
    <message>
      <source>each volume (rainflow)</source>
      <translation>各控制体（雨流计数）</translation>
    </message>
    <message>
      <source>circulation (all links)</source>
      <translation>循环运行（全部链环）</translation>
    </message>
    <message>
      <source>Rainflow histogram of the critical volume</source>
      <translation>危险控制体的雨流直方图</translation>
    </message>
    <message>
      <source>Tension range</source>
      <translation>张力幅</translation>
    </message>
    <message>
      <source>Mean tension</source>
      <translation>平均张力</translation>
    </message>
    <message>
      <source>cycles counted</source>
      <translation>计数循环数</translation>
    </message>
    <message>
      <source>This run has no fatigue figures: {0}</source>
      <translation>此次运行没有疲劳指标：{0}</translation>
    </message>
    <message>
      <source>it computed no samples</source>
      <translation>未计算出任何采样点</translation>
    </message>
    <message>
      <source>critical volume {0}</source>
      <translation>危险控制体 {0}</translation>
    </message>
    <message>
      <source>Rainflow histogram, volume {0}</source>
      <translation>雨流直方图，控制体 {0}</translation>
    </message>
    <message>
      <source>unlimited</source>
      <translation>无限</translation>
    </message>
    <message>
      <source>The fatigue life does not apply to this run: a jam is a transient, not a duty that repeats. Damage at control volume {0} of {1}; {2:,.0f} cycles counted there.</source>
      <translation>疲劳寿命不适用于本次运行：卡链是瞬态过程，而非重复的工作循环。损伤最大处为控制体 {0}（共 {1} 个）；该处计得 {2:,.0f} 次循环。</translation>
    </message>
    <message>
      <source>meets</source>
      <translation>满足</translation>
    </message>
    <message>
      <source>is below</source>
      <translation>低于</translation>
    </message>
    <message>
      <source>Life of the worst loaded link: {0} of this duty, at control volume {1} of {2}; {3} the objective of {4:g} h. {5:,.0f} cycles counted there.</source>
      <translation>受载最重链环的寿命：按此工况为 {0}，位于控制体 {1}（共 {2} 个）；{3}目标 {4:g} h。该处计数 {5:,.0f} 个循环。</translation>
    </message>
  </context>
  <context>
    <name>FieldPicker</name>
    <message>
      <source>Vary a field</source>
      <translation>选择要变化的字段</translation>
    </message>
    <message>
      <source>Field</source>
      <translation>字段</translation>
    </message>
    <message>
      <source>Unit</source>
      <translation>单位</translation>
    </message>
  </context>
  <context>
    <name>GettingStartedDialog</name>
    <message>
      <source>Getting started</source>
      <translation>入门指南</translation>
    </message>
    <message>
      <source>Don't show this at start again</source>
      <translation>启动时不再显示</translation>
    </message>
  </context>
  <context>
    <name>LanguageAndHelp</name>
    <message>
      <source>The translation is missing: the interface stays in English.</source>
      <translation>缺少翻译文件：界面保持英文。</translation>
    </message>
    <message>
      <source>The language changes when the run ends.</source>
      <translation>运行结束后切换语言。</translation>
    </message>
    <message>
      <source>About AFC Studio</source>
      <translation>关于 AFC Studio</translation>
    </message>
    <message>
      <source>Design and dynamic analysis of armored face conveyor power trains, after Nie et al., Sci China Tech Sci 58 (2015) 2153–2168.</source>
      <translation>刮板输送机传动系统的设计与动态分析，方法依据 Nie 等，Sci China Tech Sci 58 (2015) 2153–2168。</translation>
    </message>
    <message>
      <source>Open source under the MIT licence.</source>
      <translation>基于 MIT 许可证开源。</translation>
    </message>
  </context>
  <context>
    <name>ListTable</name>
    <message>
      <source>Add row</source>
      <translation>添加行</translation>
    </message>
    <message>
      <source>Remove row</source>
      <translation>删除行</translation>
    </message>
  </context>
  <context>
    <name>LoopDiagram</name>
    <message>
      <source>upper</source>
      <translation>上链</translation>
    </message>
    <message>
      <source>return</source>
      <translation>回空段</translation>
    </message>
    <message>
      <source>head</source>
      <translation>机头</translation>
    </message>
    <message>
      <source>tail</source>
      <translation>机尾</translation>
    </message>
    <message>
      <source>tail (idler)</source>
      <translation>机尾（从动）</translation>
    </message>
    <message>
      <source>← upper (loaded) run · {length} m between sprockets · n = {n}</source>
      <translation>← 上链（重载段）· 链轮中心距 {length} m · n = {n}</translation>
    </message>
    <message>
      <source>return run →</source>
      <translation>回空段 →</translation>
    </message>
    <message>
      <source>✕ jam: {run} run at {x} m from the head</source>
      <translation>✕ 卡链：{run}，距机头 {x} m</translation>
    </message>
  </context>
  <context>
    <name>MainMenuBar</name>
    <message>
      <source>&amp;File</source>
      <translation>文件(&amp;F)</translation>
    </message>
    <message>
      <source>&amp;Edit</source>
      <translation>编辑(&amp;E)</translation>
    </message>
    <message>
      <source>&amp;Tools</source>
      <translation>工具(&amp;T)</translation>
    </message>
    <message>
      <source>&amp;Catalog…</source>
      <translation>部件库(&amp;C)…</translation>
    </message>
    <message>
      <source>Browse, add, edit and import components</source>
      <translation>浏览、添加、编辑和导入部件</translation>
    </message>
    <message>
      <source>C&amp;alibrate…</source>
      <translation>标定(&amp;A)…</translation>
    </message>
    <message>
      <source>Fit unknown parameters to published or measured figures (from the stage 2 runs)</source>
      <translation>将未知参数拟合到公布或实测的指标（基于阶段 2 的仿真）</translation>
    </message>
    <message>
      <source>&amp;Overlay measured CSV…</source>
      <translation>叠加实测 CSV(&amp;O)…</translation>
    </message>
    <message>
      <source>Show a measured series as dashed curves on the stage 2 and stage 3 plots</source>
      <translation>在阶段 2 和阶段 3 的曲线图上以虚线显示实测序列</translation>
    </message>
    <message>
      <source>Clear measured overlay</source>
      <translation>清除实测叠加曲线</translation>
    </message>
    <message>
      <source>&amp;Preferences…</source>
      <translation>首选项(&amp;P)…</translation>
    </message>
    <message>
      <source>Language of the interface</source>
      <translation>界面语言</translation>
    </message>
    <message>
      <source>&amp;Help</source>
      <translation>帮助(&amp;H)</translation>
    </message>
    <message>
      <source>&amp;New</source>
      <translation>新建(&amp;N)</translation>
    </message>
    <message>
      <source>A new project from the SGZ1000/2000 template</source>
      <translation>以 SGZ1000/2000 为模板新建项目</translation>
    </message>
    <message>
      <source>&amp;Open…</source>
      <translation>打开(&amp;O)…</translation>
    </message>
    <message>
      <source>Open &amp;Recent</source>
      <translation>最近打开(&amp;R)</translation>
    </message>
    <message>
      <source>Open Recor&amp;ding or Stored Run…</source>
      <translation>打开监测记录或已存储的运行(&amp;D)…</translation>
    </message>
    <message>
      <source>Evaluate a monitor recording or a stored run (.h5) in stage 3</source>
      <translation>在第 3 阶段评价监测记录或已存储的运行（.h5）</translation>
    </message>
    <message>
      <source>&amp;Save</source>
      <translation>保存(&amp;S)</translation>
    </message>
    <message>
      <source>Save &amp;As…</source>
      <translation>另存为(&amp;A)…</translation>
    </message>
    <message>
      <source>Save the Runs' Time Series Too</source>
      <translation>同时保存运行的时间序列</translation>
    </message>
    <message>
      <source>Saving also writes every run's time series to name.runs.npz beside the project (summaries are always saved)</source>
      <translation>保存时同时把每次运行的时间序列写入项目旁的 name.runs.npz（摘要总会保存）</translation>
    </message>
    <message>
      <source>Project &amp;Properties…</source>
      <translation>项目属性(&amp;P)…</translation>
    </message>
    <message>
      <source>Name, customer, site, revision, engineer: the report's title page</source>
      <translation>名称、客户、现场、版本、工程师：报告的封面</translation>
    </message>
    <message>
      <source>&amp;Export</source>
      <translation>导出(&amp;E)</translation>
    </message>
    <message>
      <source>Run results (CSV, MAT, JSON summary or Excel)…</source>
      <translation>运行结果（CSV、MAT、JSON 摘要或 Excel）…</translation>
    </message>
    <message>
      <source>Study table (Parquet, CSV or Excel)…</source>
      <translation>研究结果表（Parquet、CSV 或 Excel）…</translation>
    </message>
    <message>
      <source>The evaluated run's time series or summary, by the file's extension</source>
      <translation>所评价运行的时间序列或摘要，格式由文件扩展名决定</translation>
    </message>
    <message>
      <source>Sta&amp;ge</source>
      <translation>阶段(&amp;G)</translation>
    </message>
    <message>
      <source>&amp;Settings</source>
      <translation>设置(&amp;S)</translation>
    </message>
    <message>
      <source>Report (PDF or HTML)…</source>
      <translation>报告（PDF 或 HTML）…</translation>
    </message>
    <message>
      <source>The project, its design and every run of this session</source>
      <translation>项目、设计及本次会话的全部运行</translation>
    </message>
    <message>
      <source>The cases of the last design study with their figures</source>
      <translation>最近一次设计研究的工况及其指标</translation>
    </message>
    <message>
      <source>Study plot (PNG or SVG)…</source>
      <translation>研究图表（PNG 或 SVG）…</translation>
    </message>
    <message>
      <source>Design workbook (Excel)…</source>
      <translation>设计工作簿（Excel）…</translation>
    </message>
    <message>
      <source>Stage 1's design table, its checks and the selection from the catalog</source>
      <translation>阶段 1 的设计表、校核及从样本库中的选型</translation>
    </message>
    <message>
      <source>&amp;Quit</source>
      <translation>退出(&amp;Q)</translation>
    </message>
    <message>
      <source>&amp;Undo</source>
      <translation>撤销(&amp;U)</translation>
    </message>
    <message>
      <source>&amp;Redo</source>
      <translation>重做(&amp;R)</translation>
    </message>
    <message>
      <source>&amp;Getting started</source>
      <translation>入门指南(&amp;G)</translation>
    </message>
    <message>
      <source>&amp;Model reference</source>
      <translation>模型说明(&amp;M)</translation>
    </message>
    <message>
      <source>&amp;About AFC Studio</source>
      <translation>关于 AFC Studio(&amp;A)</translation>
    </message>
  </context>
  <context>
    <name>MainWindow</name>
    <message>
      <source>Cannot open the project</source>
      <translation>无法打开项目</translation>
    </message>
    <message>
      <source>The example project opens instead.</source>
      <translation>改为打开示例项目。</translation>
    </message>
    <message>
      <source>Preliminary design</source>
      <translation>初步设计</translation>
    </message>
    <message>
      <source>Dynamic simulation</source>
      <translation>动态仿真</translation>
    </message>
    <message>
      <source>Result evaluation</source>
      <translation>结果评价</translation>
    </message>
    <message>
      <source>not started</source>
      <translation>未开始</translation>
    </message>
    <message>
      <source>done</source>
      <translation>已完成</translation>
    </message>
    <message>
      <source>out of date</source>
      <translation>需更新</translation>
    </message>
    <message>
      <source>running…</source>
      <translation>运行中…</translation>
    </message>
    <message>
      <source>Design studies</source>
      <translation>设计研究</translation>
    </message>
    <message>
      <source>Monitor</source>
      <translation>在线监测</translation>
    </message>
    <message>
      <source>Not started yet</source>
      <translation>尚未开始</translation>
    </message>
    <message>
      <source>Done and up to date</source>
      <translation>已完成且为最新</translation>
    </message>
    <message>
      <source>A simulation is running</source>
      <translation>仿真正在运行</translation>
    </message>
    <message>
      <source>An input it depends on changed since: redo this stage</source>
      <translation>所依赖的输入已更改：请重新执行此阶段</translation>
    </message>
    <message>
      <source>done with 1 warning</source>
      <translation>已完成，1 项警告</translation>
    </message>
    <message>
      <source>done with {count} warnings</source>
      <translation>已完成，{count} 项警告</translation>
    </message>
    <message>
      <source>Checks of the design that fail:</source>
      <translation>未通过的设计校核：</translation>
    </message>
    <message>
      <source>done with 1 failure</source>
      <translation>已完成，1 项未通过</translation>
    </message>
    <message>
      <source>done with {count} failures</source>
      <translation>已完成，{count} 项未通过</translation>
    </message>
    <message>
      <source>Checks of the run that fail:</source>
      <translation>本次运行未通过的校核：</translation>
    </message>
    <message>
      <source>AFC Studio project (*.afc);;All files (*)</source>
      <translation>AFC Studio 项目 (*.afc);;所有文件 (*)</translation>
    </message>
    <message>
      <source>The catalog selection is in the project: stage 2 starts from it.</source>
      <translation>部件库选型已写入项目：阶段 2 以此为起点。</translation>
    </message>
    <message>
      <source>Simulating {scenario}…</source>
      <translation>正在仿真 {scenario}…</translation>
    </message>
    <message>
      <source>not saved yet</source>
      <translation>尚未保存</translation>
    </message>
  </context>
  <context>
    <name>MappingEditor</name>
    <message>
      <source>OPC UA mapping (*.toml)</source>
      <translation>OPC UA 映射 (*.toml)</translation>
    </message>
    <message>
      <source>Certificates and keys (*.pem *.der);;All files (*)</source>
      <translation>证书和密钥 (*.pem *.der);;所有文件 (*)</translation>
    </message>
    <message>
      <source>None (no signing, no encryption)</source>
      <translation>无（不签名、不加密）</translation>
    </message>
    <message>
      <source>Sign (Basic256Sha256)</source>
      <translation>签名 (Basic256Sha256)</translation>
    </message>
    <message>
      <source>Sign and encrypt (Basic256Sha256)</source>
      <translation>签名并加密 (Basic256Sha256)</translation>
    </message>
    <message>
      <source>Node id</source>
      <translation>节点 ID</translation>
    </message>
    <message>
      <source>Model signal</source>
      <translation>模型信号</translation>
    </message>
    <message>
      <source>Node's unit</source>
      <translation>节点单位</translation>
    </message>
    <message>
      <source>Scale (×)</source>
      <translation>比例 (×)</translation>
    </message>
    <message>
      <source>Offset (in unit)</source>
      <translation>偏移（节点单位）</translation>
    </message>
    <message>
      <source>Min (in unit)</source>
      <translation>最小值（节点单位）</translation>
    </message>
    <message>
      <source>Max (in unit)</source>
      <translation>最大值（节点单位）</translation>
    </message>
    <message>
      <source>Path</source>
      <translation>路径</translation>
    </message>
    <message>
      <source>Type</source>
      <translation>类型</translation>
    </message>
    <message>
      <source>Unit</source>
      <translation>单位</translation>
    </message>
    <message>
      <source>Mapping editor</source>
      <translation>映射编辑器</translation>
    </message>
    <message>
      <source>Load…</source>
      <translation>载入…</translation>
    </message>
    <message>
      <source>Read another mapping file into the editor</source>
      <translation>将另一个映射文件读入编辑器</translation>
    </message>
    <message>
      <source>Save</source>
      <translation>保存</translation>
    </message>
    <message>
      <source>Save as…</source>
      <translation>另存为…</translation>
    </message>
    <message>
      <source>Cancel</source>
      <translation>取消</translation>
    </message>
    <message>
      <source>Close without writing: every change is discarded</source>
      <translation>关闭而不写入：放弃所有更改</translation>
    </message>
    <message>
      <source>Undo</source>
      <translation>撤销</translation>
    </message>
    <message>
      <source>Choose the file (it must lie in the mapping file's folder)</source>
      <translation>选择文件（须位于映射文件所在文件夹中）</translation>
    </message>
    <message>
      <source>Server</source>
      <translation>服务器</translation>
    </message>
    <message>
      <source>Endpoint URL</source>
      <translation>端点 URL</translation>
    </message>
    <message>
      <source>The controller's sample period: how often the server samples each node</source>
      <translation>控制器的采样周期：服务器对每个节点采样的间隔</translation>
    </message>
    <message>
      <source>How often the server sends what it sampled</source>
      <translation>服务器发送所采样数据的间隔</translation>
    </message>
    <message>
      <source>How long an answer of the server may take</source>
      <translation>服务器应答的最长等待时间</translation>
    </message>
    <message>
      <source>sampling</source>
      <translation>采样</translation>
    </message>
    <message>
      <source>publishing</source>
      <translation>发布</translation>
    </message>
    <message>
      <source>timeout</source>
      <translation>超时</translation>
    </message>
    <message>
      <source>Intervals</source>
      <translation>间隔</translation>
    </message>
    <message>
      <source>Security</source>
      <translation>安全</translation>
    </message>
    <message>
      <source>this client's certificate, e.g. pki/monitor-cert.pem</source>
      <translation>本客户端的证书，例如 pki/monitor-cert.pem</translation>
    </message>
    <message>
      <source>this client's private key</source>
      <translation>本客户端的私钥</translation>
    </message>
    <message>
      <source>optional: the server's, to be sure it is the face's</source>
      <translation>可选：服务器的证书，用以确认是该工作面的服务器</translation>
    </message>
    <message>
      <source>Certificate</source>
      <translation>证书</translation>
    </message>
    <message>
      <source>Private key</source>
      <translation>私钥</translation>
    </message>
    <message>
      <source>Server certificate</source>
      <translation>服务器证书</translation>
    </message>
    <message>
      <source>user</source>
      <translation>用户</translation>
    </message>
    <message>
      <source>password</source>
      <translation>密码</translation>
    </message>
    <message>
      <source>or: the password from the system keyring's entry of this service, e.g. afc-studio-face</source>
      <translation>或：密码取自系统密钥环中该服务的条目，例如 afc-studio-face</translation>
    </message>
    <message>
      <source>Environment variables</source>
      <translation>环境变量</translation>
    </message>
    <message>
      <source>Keyring service</source>
      <translation>密钥环服务</translation>
    </message>
    <message>
      <source>The NAMES of the environment variables holding the user and the password (or a keyring service holding the password): the password itself is never stored in the mapping. Empty: no user.</source>
      <translation>此处填写保存用户名和密码的环境变量的名称（或保存密码的密钥环服务）：映射文件中从不保存密码本身。留空：不使用用户。</translation>
    </message>
    <message>
      <source>Signals</source>
      <translation>信号</translation>
    </message>
    <message>
      <source>value = node × scale + offset, in the node's unit; a value outside [min, max] is flagged, not passed on (empty: no limit)</source>
      <translation>值 = 节点值 × 比例 + 偏移，单位为节点单位；超出 [最小值, 最大值] 的值被标记而不传递（留空：无限制）</translation>
    </message>
    <message>
      <source>Add row</source>
      <translation>添加行</translation>
    </message>
    <message>
      <source>Remove rows</source>
      <translation>删除行</translation>
    </message>
    <message>
      <source>Remove the selected rows (Undo, Ctrl+Z, brings them back)</source>
      <translation>删除所选行（撤销 Ctrl+Z 可恢复）</translation>
    </message>
    <message>
      <source>Undo removal</source>
      <translation>撤销删除</translation>
    </message>
    <message>
      <source>The server's nodes</source>
      <translation>服务器的节点</translation>
    </message>
    <message>
      <source>Browse server…</source>
      <translation>浏览服务器…</translation>
    </message>
    <message>
      <source>Connect with the settings on the left and list the variables holding a number under Objects</source>
      <translation>按左侧设置连接，并列出 Objects 下保存数值的变量</translation>
    </message>
    <message>
      <source>Not browsed yet.</source>
      <translation>尚未浏览。</translation>
    </message>
    <message>
      <source>Add selected</source>
      <translation>添加所选</translation>
    </message>
    <message>
      <source>A row for each selected node (double-click adds one)</source>
      <translation>为每个所选节点添加一行（双击添加一个）</translation>
    </message>
    <message>
      <source>Suggest</source>
      <translation>建议</translation>
    </message>
    <message>
      <source>A row for each node whose path names a model signal (Drives/head/motor_power → head_motor_power) not mapped yet</source>
      <translation>为路径指明某个尚未映射的模型信号的每个节点添加一行（Drives/head/motor_power → head_motor_power）</translation>
    </message>
    <message>
      <source>Mapping file: {path}</source>
      <translation>映射文件：{path}</translation>
    </message>
    <message>
      <source>Mapping file: new (Save asks where)</source>
      <translation>映射文件：新建（保存时询问位置）</translation>
    </message>
    <message>
      <source>Certificate or key file</source>
      <translation>证书或密钥文件</translation>
    </message>
    <message>
      <source>Signals row {row}: {field} = (empty): give a number ({default} by default)</source>
      <translation>信号第 {row} 行：{field} = （空）：请填写数值（默认 {default}）</translation>
    </message>
    <message>
      <source>Signals row {row}: {field} = {value}: not a number</source>
      <translation>信号第 {row} 行：{field} = {value}：不是数值</translation>
    </message>
    <message>
      <source>Signals: map at least one node (Add row, or Browse server… then Suggest)</source>
      <translation>信号：至少映射一个节点（添加行，或浏览服务器…后点建议）</translation>
    </message>
    <message>
      <source>signals row {row}: </source>
      <translation>信号第 {row} 行：</translation>
    </message>
    <message>
      <source>Save the mapping</source>
      <translation>保存映射</translation>
    </message>
    <message>
      <source>{path}: cannot be written ({problem})</source>
      <translation>{path}：无法写入（{problem}）</translation>
    </message>
    <message>
      <source>Load a mapping</source>
      <translation>载入映射</translation>
    </message>
    <message>
      <source>Cannot browse: {problem}</source>
      <translation>无法浏览：{problem}</translation>
    </message>
    <message>
      <source>Browsing {endpoint}…</source>
      <translation>正在浏览 {endpoint}…</translation>
    </message>
    <message>
      <source>EURange {low} … {high} {unit}</source>
      <translation>量程 (EURange) {low} … {high} {unit}</translation>
    </message>
    <message>
      <source>Variables holding a number: {count}; naming a model signal: {signals}.</source>
      <translation>保存数值的变量：{count} 个；其中指明模型信号的：{signals} 个。</translation>
    </message>
    <message>
      <source>The browse stopped after {limit} nodes: the server has more; type their node ids in.</source>
      <translation>浏览在查看 {limit} 个节点后停止：服务器还有更多节点，请手动输入其节点 ID。</translation>
    </message>
    <message>
      <source>The browse stopped {depth} levels below Objects: deeper nodes were not looked at; type their node ids in.</source>
      <translation>浏览在 Objects 以下 {depth} 层处停止：更深的节点未被查看，请手动输入其节点 ID。</translation>
    </message>
    <message>
      <source>Browsing failed: {message}</source>
      <translation>浏览失败：{message}</translation>
    </message>
    <message>
      <source>Suggest added {count} rows.</source>
      <translation>建议添加了 {count} 行。</translation>
    </message>
  </context>
  <context>
    <name>MeasuredDialog</name>
    <message>
      <source>Measured data (*.csv *.txt *.xlsx *.xlsm *.h5 *.hdf5);;All files (*)</source>
      <translation>实测数据 (*.csv *.txt *.xlsx *.xlsm *.h5 *.hdf5);;所有文件 (*)</translation>
    </message>
    <message>
      <source>Use</source>
      <translation>使用</translation>
    </message>
    <message>
      <source>Column</source>
      <translation>列</translation>
    </message>
    <message>
      <source>Model signal</source>
      <translation>模型信号</translation>
    </message>
    <message>
      <source>Volume</source>
      <translation>控制体</translation>
    </message>
    <message>
      <source>Unit</source>
      <translation>单位</translation>
    </message>
    <message>
      <source>Tolerance (RMS)</source>
      <translation>容差（均方根）</translation>
    </message>
    <message>
      <source>Import a measured CSV</source>
      <translation>导入实测 CSV</translation>
    </message>
    <message>
      <source>File</source>
      <translation>文件</translation>
    </message>
    <message>
      <source>Compared with the run of</source>
      <translation>与此工况的仿真比较</translation>
    </message>
    <message>
      <source>Window from</source>
      <translation>时间窗起点</translation>
    </message>
    <message>
      <source>Window to</source>
      <translation>时间窗终点</translation>
    </message>
    <message>
      <source>Points in the window</source>
      <translation>时间窗内的点数</translation>
    </message>
    <message>
      <source>tick at least one column</source>
      <translation>请至少勾选一列</translation>
    </message>
    <message>
      <source>measured {file}</source>
      <translation>实测 {file}</translation>
    </message>
  </context>
  <context>
    <name>ModelReferenceDialog</name>
    <message>
      <source>Model reference</source>
      <translation>模型说明</translation>
    </message>
  </context>
  <context>
    <name>MonitorPage</name>
    <message>
      <source>Result store (*.h5)</source>
      <translation>结果存储 (*.h5)</translation>
    </message>
    <message>
      <source>Recordings (*.csv *.xlsx *.h5);;All files (*)</source>
      <translation>记录文件 (*.csv *.xlsx *.h5);;所有文件 (*)</translation>
    </message>
    <message>
      <source>OPC UA mapping (*.toml)</source>
      <translation>OPC UA 映射 (*.toml)</translation>
    </message>
    <message>
      <source>Jam</source>
      <translation>卡链</translation>
    </message>
    <message>
      <source>Slack chain</source>
      <translation>链条松弛</translation>
    </message>
    <message>
      <source>Overload</source>
      <translation>过载</translation>
    </message>
    <message>
      <source>Load share</source>
      <translation>功率分配</translation>
    </message>
    <message>
      <source>Signal loss</source>
      <translation>信号丢失</translation>
    </message>
    <message>
      <source>raised</source>
      <translation>触发</translation>
    </message>
    <message>
      <source>cleared</source>
      <translation>解除</translation>
    </message>
    <message>
      <source>Time (s)</source>
      <translation>时间 (s)</translation>
    </message>
    <message>
      <source>Alarm</source>
      <translation>报警</translation>
    </message>
    <message>
      <source>State</source>
      <translation>状态</translation>
    </message>
    <message>
      <source>Message</source>
      <translation>信息</translation>
    </message>
    <message>
      <source>Value</source>
      <translation>数值</translation>
    </message>
    <message>
      <source>Choose a source and press Start.</source>
      <translation>选择数据源，然后按“开始”。</translation>
    </message>
    <message>
      <source>Open the recording in stage 3</source>
      <translation>在第 3 阶段打开记录</translation>
    </message>
    <message>
      <source>Evaluate the recording as a run: its checks, fatigue and tension surface</source>
      <translation>将记录作为一次运行评价：校核、疲劳和张力曲面</translation>
    </message>
    <message>
      <source>Choose the file</source>
      <translation>选择文件</translation>
    </message>
    <message>
      <source>Connect</source>
      <translation>连接</translation>
    </message>
    <message>
      <source>OPC UA server</source>
      <translation>OPC UA 服务器</translation>
    </message>
    <message>
      <source>Replay a recording</source>
      <translation>回放记录</translation>
    </message>
    <message>
      <source>Source</source>
      <translation>数据源</translation>
    </message>
    <message>
      <source>opc.tcp://host:4840 (empty: the mapping's)</source>
      <translation>opc.tcp://主机:4840（留空：使用映射中的）</translation>
    </message>
    <message>
      <source>mapping of nodes to signals (.toml)</source>
      <translation>节点到信号的映射 (.toml)</translation>
    </message>
    <message>
      <source>Endpoint URL</source>
      <translation>端点 URL</translation>
    </message>
    <message>
      <source>The mapping editor: the server's settings, a browse of its nodes and the signals they carry</source>
      <translation>映射编辑器：服务器设置、浏览其节点及节点所载信号</translation>
    </message>
    <message>
      <source>Mapping file</source>
      <translation>映射文件</translation>
    </message>
    <message>
      <source>measured CSV, .xlsx or result store (.h5)</source>
      <translation>实测 CSV、.xlsx 或结果存储 (.h5)</translation>
    </message>
    <message>
      <source>as fast as it computes</source>
      <translation>按计算速度尽快</translation>
    </message>
    <message>
      <source>Replay at this many times real time (0: as fast as the estimator takes the samples)</source>
      <translation>以实时的若干倍回放（0：估计器取样本有多快就多快）</translation>
    </message>
    <message>
      <source>Recording</source>
      <translation>记录</translation>
    </message>
    <message>
      <source>Speed (× real time)</source>
      <translation>速度（× 实时）</translation>
    </message>
    <message>
      <source>The scenario the face runs as: its loading, tensioning and drive settings are the model's</source>
      <translation>工作面按此工况运行：模型采用其装载、张紧和驱动设置</translation>
    </message>
    <message>
      <source>Operating scenario</source>
      <translation>运行工况</translation>
    </message>
    <message>
      <source>Control volumes n of the model (even, {low}–{high}); fewer compute faster</source>
      <translation>模型的控制体数 n（偶数，{low}–{high}）；越少计算越快</translation>
    </message>
    <message>
      <source>Control volumes n</source>
      <translation>控制体数 n</translation>
    </message>
    <message>
      <source>Models run side by side, each with its own guess of friction and bulk ({low}–{high}); their spread is the band</source>
      <translation>并行运行的模型数，各自对摩擦和物料量有不同的猜测（{low}–{high}）；其离散程度即为不确定带</translation>
    </message>
    <message>
      <source>Ensemble members</source>
      <translation>集合成员数</translation>
    </message>
    <message>
      <source>Correct the model from the measurements</source>
      <translation>用实测值校正模型</translation>
    </message>
    <message>
      <source>On: the ensemble Kalman filter follows friction, bulk and a jam. Off: the open-loop model alone, one member</source>
      <translation>开：集合卡尔曼滤波跟踪摩擦、物料量和卡链。关：仅开环模型，一个成员</translation>
    </message>
    <message>
      <source>Estimator</source>
      <translation>估计器</translation>
    </message>
    <message>
      <source>Record to a result store</source>
      <translation>记录到结果存储</translation>
    </message>
    <message>
      <source>Measured and estimated signals, written as a run that stage 3 can evaluate</source>
      <translation>实测与估计信号，写成第 3 阶段可评价的运行</translation>
    </message>
    <message>
      <source>empty: a new file beside the project (.h5)</source>
      <translation>留空：在项目旁新建文件 (.h5)</translation>
    </message>
    <message>
      <source>Start</source>
      <translation>开始</translation>
    </message>
    <message>
      <source>Stop</source>
      <translation>停止</translation>
    </message>
    <message>
      <source>End the session; the recording is closed complete</source>
      <translation>结束本次监测；记录完整关闭</translation>
    </message>
    <message>
      <source>Alarms</source>
      <translation>报警</translation>
    </message>
    <message>
      <source>OPC UA mapping file</source>
      <translation>OPC UA 映射文件</translation>
    </message>
    <message>
      <source>Edit…</source>
      <translation>编辑…</translation>
    </message>
    <message>
      <source>New…</source>
      <translation>新建…</translation>
    </message>
    <message>
      <source>Recording to replay</source>
      <translation>要回放的记录</translation>
    </message>
    <message>
      <source>Record to</source>
      <translation>记录到</translation>
    </message>
    <message>
      <source>an even whole number from {low} to {high}</source>
      <translation>{low} 到 {high} 之间的偶数</translation>
    </message>
    <message>
      <source>a whole number from {low} to {high}</source>
      <translation>{low} 到 {high} 之间的整数</translation>
    </message>
    <message>
      <source>{field} = {value}: not a whole number; allowed: {allowed}</source>
      <translation>{field} = {value}：不是整数；允许：{allowed}</translation>
    </message>
    <message>
      <source>{field} = {value}: out of range; allowed: {allowed}</source>
      <translation>{field} = {value}：超出范围；允许：{allowed}</translation>
    </message>
    <message>
      <source>{field}: choose a file</source>
      <translation>{field}：请选择文件</translation>
    </message>
    <message>
      <source>{field} = {value}: no such file</source>
      <translation>{field} = {value}：文件不存在</translation>
    </message>
    <message>
      <source>Endpoint URL = {value}: allowed: opc.tcp://host:port, or empty for the mapping's</source>
      <translation>端点 URL = {value}：允许：opc.tcp://主机:端口，或留空使用映射中的</translation>
    </message>
    <message>
      <source>Operating scenario: the project has none</source>
      <translation>运行工况：项目中没有工况</translation>
    </message>
    <message>
      <source>Recording file = {value}: allowed: a file name ending in .h5</source>
      <translation>记录文件 = {value}：允许：以 .h5 结尾的文件名</translation>
    </message>
    <message>
      <source>Recording file = {value}: its folder does not exist</source>
      <translation>记录文件 = {value}：其文件夹不存在</translation>
    </message>
    <message>
      <source>Recording file = {value}: {problem}</source>
      <translation>记录文件 = {value}：{problem}</translation>
    </message>
    <message>
      <source>Starting: reading the source and building {members} models of {n} volumes…</source>
      <translation>正在启动：读取数据源并建立 {members} 个 {n} 控制体的模型…</translation>
    </message>
    <message>
      <source>Stopping…</source>
      <translation>正在停止…</translation>
    </message>
    <message>
      <source>Friction factor —  ·  bulk on the chain —  ·  jam: none</source>
      <translation>摩擦系数倍数 —  ·  链上物料 —  ·  卡链：无</translation>
    </message>
    <message>
      <source>none</source>
      <translation>无</translation>
    </message>
    <message>
      <source>detected, finding its place…</source>
      <translation>已检测到，正在确定位置…</translation>
    </message>
    <message>
      <source>at {place} m along the loop from the head, since {since} s</source>
      <translation>自机头沿链环 {place} m 处，始于 {since} s</translation>
    </message>
    <message>
      <source>Friction factor &lt;b&gt;{friction}&lt;/b&gt; ± {friction_sd}  ·  bulk on the chain &lt;b&gt;{bulk} t&lt;/b&gt; ± {bulk_sd} %  ·  jam: {jam}</source>
      <translation>摩擦系数倍数 &lt;b&gt;{friction}&lt;/b&gt; ± {friction_sd}  ·  链上物料 &lt;b&gt;{bulk} t&lt;/b&gt; ± {bulk_sd} %  ·  卡链：{jam}</translation>
    </message>
    <message>
      <source>Replaying {file} ({speed})</source>
      <translation>正在回放 {file}（{speed}）</translation>
    </message>
    <message>
      <source>Connecting to {endpoint}</source>
      <translation>正在连接 {endpoint}</translation>
    </message>
    <message>
      <source>Connected to {endpoint}</source>
      <translation>已连接 {endpoint}</translation>
    </message>
    <message>
      <source>Reconnecting to {endpoint}</source>
      <translation>正在重新连接 {endpoint}</translation>
    </message>
    <message>
      <source>Disconnected from {endpoint}</source>
      <translation>已断开 {endpoint}</translation>
    </message>
    <message>
      <source>the mapping's server</source>
      <translation>映射中的服务器</translation>
    </message>
    <message>
      <source>{frames} frames · {gaps} gaps · latency {latency} ms · CPU {cpu} % of a core</source>
      <translation>{frames} 帧 · {gaps} 次中断 · 延迟 {latency} ms · CPU 占单核 {cpu} %</translation>
    </message>
    <message>
      <source>{alarm} cleared</source>
      <translation>{alarm}已解除</translation>
    </message>
    <message>
      <source>Jam {place} m along the loop from the head</source>
      <translation>卡链：自机头沿链环 {place} m 处</translation>
    </message>
    <message>
      <source>Jam: the drives stall against the model; its place is being found</source>
      <translation>卡链：驱动相对模型失速；正在确定卡链位置</translation>
    </message>
    <message>
      <source>Slack chain at the tail sprocket: {value} kN (minimum {limit} kN)</source>
      <translation>机尾链轮处链条松弛：{value} kN（最小 {limit} kN）</translation>
    </message>
    <message>
      <source>Tension {value} kN above the allowed {limit} kN</source>
      <translation>张力 {value} kN 超过允许的 {limit} kN</translation>
    </message>
    <message>
      <source>Head share of the power {value} % against {expected} %</source>
      <translation>机头功率份额 {value} %，应为 {expected} %</translation>
    </message>
    <message>
      <source>No data for {seconds} s: {reason}</source>
      <translation>{seconds} s 无数据：{reason}</translation>
    </message>
    <message>
      <source>No valid value of {signals}</source>
      <translation>{signals} 无有效值</translation>
    </message>
    <message>
      <source>Stopped before the session started.</source>
      <translation>监测开始前已停止。</translation>
    </message>
    <message>
      <source>Stopped</source>
      <translation>已停止</translation>
    </message>
    <message>
      <source>Finished: the source ended</source>
      <translation>已完成：数据源结束</translation>
    </message>
    <message>
      <source>Stopped (the source did not answer and was cancelled)</source>
      <translation>已停止（数据源无响应，已取消）</translation>
    </message>
    <message>
      <source>The monitor stopped: {message}</source>
      <translation>监测已停止：{message}</translation>
    </message>
    <message>
      <source>. Recorded {samples} samples to {file}</source>
      <translation>。已记录 {samples} 个样本到 {file}</translation>
    </message>
  </context>
  <context>
    <name>MonitorPlots</name>
    <message>
      <source>head sprocket</source>
      <translation>机头链轮</translation>
    </message>
    <message>
      <source>upper run, middle</source>
      <translation>上链中部</translation>
    </message>
    <message>
      <source>tail sprocket</source>
      <translation>机尾链轮</translation>
    </message>
    <message>
      <source>return run, middle</source>
      <translation>回空段中部</translation>
    </message>
    <message>
      <source>Motor power: measured and model</source>
      <translation>电动机功率：实测与模型</translation>
    </message>
    <message>
      <source>Power</source>
      <translation>功率</translation>
    </message>
    <message>
      <source>Sprocket speed: measured and model</source>
      <translation>链轮转速：实测与模型</translation>
    </message>
    <message>
      <source>Speed</source>
      <translation>转速</translation>
    </message>
    <message>
      <source>Estimated chain tension (band: ±2 sd)</source>
      <translation>估计的链条张力（带：±2 倍标准差）</translation>
    </message>
    <message>
      <source>Tension</source>
      <translation>张力</translation>
    </message>
    <message>
      <source>Tension along the loop now (band: ±2 sd)</source>
      <translation>当前沿链环的张力（带：±2 倍标准差）</translation>
    </message>
    <message>
      <source>Place along the loop from the head</source>
      <translation>自机头起沿链环的位置</translation>
    </message>
    <message>
      <source>estimated tension</source>
      <translation>估计张力</translation>
    </message>
    <message>
      <source>jam</source>
      <translation>卡链</translation>
    </message>
    <message>
      <source>{drive} measured</source>
      <translation>{drive}实测</translation>
    </message>
    <message>
      <source>{drive} model</source>
      <translation>{drive}模型</translation>
    </message>
  </context>
  <context>
    <name>ParameterPicker</name>
    <message>
      <source>Add a parameter to fit</source>
      <translation>添加待拟合参数</translation>
    </message>
    <message>
      <source>Field</source>
      <translation>字段</translation>
    </message>
    <message>
      <source>Unit</source>
      <translation>单位</translation>
    </message>
    <message>
      <source>Value</source>
      <translation>数值</translation>
    </message>
    <message>
      <source>Choose the field whose value is unknown (double-click):</source>
      <translation>选择数值未知的字段（双击）：</translation>
    </message>
  </context>
  <context>
    <name>PreferencesDialog</name>
    <message>
      <source>Preferences</source>
      <translation>首选项</translation>
    </message>
    <message>
      <source>System</source>
      <translation>跟随系统</translation>
    </message>
    <message>
      <source>Language:</source>
      <translation>语言：</translation>
    </message>
    <message>
      <source>System follows the language of the operating system.</source>
      <translation>“跟随系统”使用操作系统的语言。</translation>
    </message>
  </context>
  <context>
    <name>ProjectDocument</name>
    <message>
      <source>Edit {what}</source>
      <translation>编辑 {what}</translation>
    </message>
  </context>
  <context>
    <name>ProjectFiles</name>
    <message>
      <source>Unsaved changes</source>
      <translation>未保存的更改</translation>
    </message>
    <message>
      <source>Save the changes to {project} before closing it?</source>
      <translation>关闭前是否保存对 {project} 的更改？</translation>
    </message>
    <message>
      <source>Open project</source>
      <translation>打开项目</translation>
    </message>
    <message>
      <source>Cannot open the project</source>
      <translation>无法打开项目</translation>
    </message>
    <message>
      <source>The runs' time series were not restored: {problem}</source>
      <translation>未能恢复运行的时间序列：{problem}</translation>
    </message>
    <message>
      <source>Save project as</source>
      <translation>项目另存为</translation>
    </message>
    <message>
      <source>Cannot save the project</source>
      <translation>无法保存项目</translation>
    </message>
    <message>
      <source>{path} is one of the installed examples, which stay as shipped; save the project to a file of your own.</source>
      <translation>{path} 是随软件安装的示例，保持原样；请把项目另存为您自己的文件。</translation>
    </message>
    <message>
      <source>Saved {path}</source>
      <translation>已保存 {path}</translation>
    </message>
    <message>
      <source>(no recent projects)</source>
      <translation>（无最近项目）</translation>
    </message>
    <message>
      <source>The project could not be saved to {path}: {reason}.</source>
      <translation>项目无法保存到 {path}：{reason}。</translation>
    </message>
    <message>
      <source>Save it to another file with Save As…, or cancel.</source>
      <translation>可用“另存为…”保存到其他文件，或取消。</translation>
    </message>
    <message>
      <source>Save As…</source>
      <translation>另存为…</translation>
    </message>
    <message>
      <source>the disk or folder is read-only</source>
      <translation>磁盘或文件夹为只读</translation>
    </message>
    <message>
      <source>you have no permission to write there</source>
      <translation>您没有写入该位置的权限</translation>
    </message>
    <message>
      <source>the disk is full</source>
      <translation>磁盘已满</translation>
    </message>
    <message>
      <source>its folder does not exist</source>
      <translation>其所在文件夹不存在</translation>
    </message>
    <message>
      <source>Autosave failed: {error}</source>
      <translation>自动保存失败：{error}</translation>
    </message>
    <message>
      <source>Autosave unusable</source>
      <translation>自动保存不可用</translation>
    </message>
    <message>
      <source>The autosaved project cannot be read ({error}); it is removed.</source>
      <translation>无法读取自动保存的项目（{error}），已将其删除。</translation>
    </message>
    <message>
      <source>Recover unsaved changes</source>
      <translation>恢复未保存的更改</translation>
    </message>
    <message>
      <source>AFC Studio was closed without saving {project} ({file}); its changes were autosaved at {time}.

Recover them?</source>
      <translation>AFC Studio 关闭时未保存 {project}（{file}）；其更改已于 {time} 自动保存。

是否恢复？</translation>
    </message>
    <message>
      <source>a new project</source>
      <translation>新项目</translation>
    </message>
  </context>
  <context>
    <name>ProjectPropertiesDialog</name>
    <message>
      <source>Project properties</source>
      <translation>项目属性</translation>
    </message>
    <message>
      <source>Project</source>
      <translation>项目</translation>
    </message>
    <message>
      <source>Project name</source>
      <translation>项目名称</translation>
    </message>
    <message>
      <source>For the report's title page</source>
      <translation>用于报告封面</translation>
    </message>
  </context>
  <context>
    <name>RecordDialog</name>
    <message>
      <source>Edit: {kind}</source>
      <translation>编辑：{kind}</translation>
    </message>
    <message>
      <source>Add: {kind}</source>
      <translation>添加：{kind}</translation>
    </message>
  </context>
  <context>
    <name>ReferenceDialog</name>
    <message>
      <source>Start from a reference conveyor</source>
      <translation>以参考输送机为起点</translation>
    </message>
    <message>
      <source>Type</source>
      <translation>型号</translation>
    </message>
    <message>
      <source>Length (m)</source>
      <translation>长度 (m)</translation>
    </message>
    <message>
      <source>Capacity (t/h)</source>
      <translation>运量 (t/h)</translation>
    </message>
    <message>
      <source>Chain speed (m/s)</source>
      <translation>链速 (m/s)</translation>
    </message>
    <message>
      <source>Installed power (kW)</source>
      <translation>装机功率 (kW)</translation>
    </message>
    <message>
      <source>Drives (head+tail)</source>
      <translation>驱动（机头+机尾）</translation>
    </message>
    <message>
      <source>Motor</source>
      <translation>电动机</translation>
    </message>
    <message>
      <source>The conveyor's length, capacity and chain speed become the design's inputs and targets; its drive layout, chain and drive components go into the project.</source>
      <translation>该输送机的长度、运量和链速成为设计的输入与目标；其驱动布置、链条和驱动部件写入项目。</translation>
    </message>
    <message>
      <source>Chain</source>
      <translation>链条</translation>
    </message>
  </context>
  <context>
    <name>ScenarioEditor</name>
    <message>
      <source>Selected scenario</source>
      <translation>当前工况</translation>
    </message>
  </context>
  <context>
    <name>ScenarioList</name>
    <message>
      <source>Scenarios</source>
      <translation>工况</translation>
    </message>
    <message>
      <source>Add</source>
      <translation>添加</translation>
    </message>
    <message>
      <source>Duplicate</source>
      <translation>复制</translation>
    </message>
    <message>
      <source>Rename</source>
      <translation>重命名</translation>
    </message>
    <message>
      <source>Delete</source>
      <translation>删除</translation>
    </message>
    <message>
      <source>Direct start at full load</source>
      <translation>满载直接起动</translation>
    </message>
    <message>
      <source>Add scenario {name}</source>
      <translation>添加工况 {name}</translation>
    </message>
    <message>
      <source>Duplicate scenario {name}</source>
      <translation>复制工况 {name}</translation>
    </message>
    <message>
      <source>Rename scenario</source>
      <translation>重命名工况</translation>
    </message>
    <message>
      <source>New name (unique, 1–80 characters):</source>
      <translation>新名称（唯一，1–80 个字符）：</translation>
    </message>
    <message>
      <source>scenario name</source>
      <translation>工况名称</translation>
    </message>
    <message>
      <source>Delete scenario {name}</source>
      <translation>删除工况 {name}</translation>
    </message>
  </context>
  <context>
    <name>Stage1Page</name>
    <message>
      <source>Conveyor</source>
      <translation>输送机</translation>
    </message>
    <message>
      <source>Material</source>
      <translation>物料</translation>
    </message>
    <message>
      <source>Chute</source>
      <translation>溜槽</translation>
    </message>
    <message>
      <source>Objectives of the design (shared with stage 3)</source>
      <translation>设计目标（与第 3 阶段共用）</translation>
    </message>
    <message>
      <source>Running resistance and bend friction</source>
      <translation>运行阻力与弯曲段摩擦</translation>
    </message>
    <message>
      <source>Friction of the simulation</source>
      <translation>仿真所用摩擦</translation>
    </message>
    <message>
      <source>Bend of the snaked pan line</source>
      <translation>中部槽蛇形弯曲</translation>
    </message>
    <message>
      <source>Drives</source>
      <translation>驱动</translation>
    </message>
    <message>
      <source>Automatic (best fit)</source>
      <translation>自动（最佳匹配）</translation>
    </message>
    <message>
      <source>Checks against the objectives</source>
      <translation>对照目标的校核</translation>
    </message>
    <message>
      <source>Figures of the design</source>
      <translation>设计结果</translation>
    </message>
    <message>
      <source>head</source>
      <translation>机头</translation>
    </message>
    <message>
      <source>tail</source>
      <translation>机尾</translation>
    </message>
    <message>
      <source>both</source>
      <translation>机头和机尾</translation>
    </message>
    <message>
      <source>{power:g} kW, {voltage:g} V, {speed:g} r/min, λm {ratio:g}</source>
      <translation>{power:g} kW，{voltage:g} V，{speed:g} r/min，λm {ratio:g}</translation>
    </message>
    <message>
      <source>{low:g}–{high:g} kW at {speed:g} r/min, D {diameter:g} m, {control}</source>
      <translation>{speed:g} r/min 时 {low:g}–{high:g} kW，D {diameter:g} m，{control}</translation>
    </message>
    <message>
      <source>ratio {ratio:.2f}, {torque:g} kN·m, η {efficiency:g}</source>
      <translation>传动比 {ratio:.2f}，{torque:g} kN·m，η {efficiency:g}</translation>
    </message>
    <message>
      <source>{force:g} kN breaking, {mass:g} kg/m, grade {grade}</source>
      <translation>破断载荷 {force:g} kN，{mass:g} kg/m，等级 {grade}</translation>
    </message>
    <message>
      <source>{teeth} teeth, pitch radius {radius:g} m</source>
      <translation>{teeth} 齿，节圆半径 {radius:g} m</translation>
    </message>
    <message>
      <source>{length:g} m, {capacity:g} t/h, {speed:g} m/s, {power:g} kW</source>
      <translation>{length:g} m，{capacity:g} t/h，{speed:g} m/s，{power:g} kW</translation>
    </message>
    <message>
      <source>valve-regulated</source>
      <translation>阀控充液</translation>
    </message>
    <message>
      <source>constant fill</source>
      <translation>恒定充液</translation>
    </message>
    <message>
      <source>Chain</source>
      <translation>链条</translation>
    </message>
    <message>
      <source>Head motor</source>
      <translation>机头电动机</translation>
    </message>
    <message>
      <source>Head coupler</source>
      <translation>机头液力偶合器</translation>
    </message>
    <message>
      <source>Head gearbox</source>
      <translation>机头减速器</translation>
    </message>
    <message>
      <source>Head sprocket</source>
      <translation>机头链轮</translation>
    </message>
    <message>
      <source>Tail motor</source>
      <translation>机尾电动机</translation>
    </message>
    <message>
      <source>Tail coupler</source>
      <translation>机尾液力偶合器</translation>
    </message>
    <message>
      <source>Tail gearbox</source>
      <translation>机尾减速器</translation>
    </message>
    <message>
      <source>Tail sprocket</source>
      <translation>机尾链轮</translation>
    </message>
    <message>
      <source>Eq. / required</source>
      <translation>公式 / 要求</translation>
    </message>
    <message>
      <source>Selected for the design with the {chain} chain: {demand} kW per drive.</source>
      <translation>按采用 {chain} 链条的设计选型：每台驱动 {demand} kW。</translation>
    </message>
    <message>
      <source>, </source>
      <translation>，</translation>
    </message>
    <message>
      <source>{drive} {demand} kW</source>
      <translation>{drive} {demand} kW</translation>
    </message>
    <message>
      <source>Selected for the design with the {chain} chain: {demands}.</source>
      <translation>按采用 {chain} 链条的设计选型：{demands}。</translation>
    </message>
    <message>
      <source>Start from a reference conveyor…</source>
      <translation>以参考输送机为起点…</translation>
    </message>
    <message>
      <source>Catalog…</source>
      <translation>部件库…</translation>
    </message>
    <message>
      <source>Quantity</source>
      <translation>物理量</translation>
    </message>
    <message>
      <source>Value</source>
      <translation>数值</translation>
    </message>
    <message>
      <source>Unit</source>
      <translation>单位</translation>
    </message>
    <message>
      <source>Preliminary design (recomputed as you type)</source>
      <translation>初步设计（随输入实时计算）</translation>
    </message>
    <message>
      <source>Components from the catalog</source>
      <translation>部件库选型</translation>
    </message>
    <message>
      <source>Filter by name, e.g. YBSS or 42x146</source>
      <translation>按名称筛选，如 YBSS 或 42x146</translation>
    </message>
    <message>
      <source>Only components that fit the design</source>
      <translation>仅显示符合设计的部件</translation>
    </message>
    <message>
      <source>Use these components in the project</source>
      <translation>将这些部件用于项目</translation>
    </message>
    <message>
      <source>Copy the selected components into the drives and chain for stage 2 (undoable)</source>
      <translation>将所选部件写入驱动和链条，供阶段 2 使用（可撤销）</translation>
    </message>
    <message>
      <source>The design cannot be computed: {error}</source>
      <translation>无法计算设计：{error}</translation>
    </message>
    <message>
      <source>{limit}, margin {margin}</source>
      <translation>{limit}，裕量 {margin}</translation>
    </message>
    <message>
      <source>No selection: {error}</source>
      <translation>无选型结果：{error}</translation>
    </message>
    <message>
      <source>Every component found.</source>
      <translation>所有部件均已选定。</translation>
    </message>
    <message>
      <source>Some components are missing from the catalog (see the reasons); the project keeps its own for those.</source>
      <translation>部件库中缺少部分部件（见原因说明）；这些部件保留项目原有参数。</translation>
    </message>
    <message>
      <source>The picks still changed after {rounds} rounds; check them.</source>
      <translation>经过 {rounds} 轮选型结果仍在变化，请检查。</translation>
    </message>
    <message>
      <source>Choose {part}: {name}</source>
      <translation>选择{part}：{name}</translation>
    </message>
    <message>
      <source>Choose {part} automatically</source>
      <translation>自动选择{part}</translation>
    </message>
    <message>
      <source>{name}: {specification}. {reason}</source>
      <translation>{name}：{specification}。{reason}</translation>
    </message>
    <message>
      <source>Use the catalog selection</source>
      <translation>采用部件库选型</translation>
    </message>
    <message>
      <source>Start from {name}</source>
      <translation>以 {name} 为起点</translation>
    </message>
  </context>
  <context>
    <name>Stage2Page</name>
    <message>
      <source>Scenario</source>
      <translation>工况</translation>
    </message>
    <message>
      <source>Motor model (dq: two-axis electrical circuit)</source>
      <translation>电动机模型（dq：两相轴系电路模型）</translation>
    </message>
    <message>
      <source>Discretisation</source>
      <translation>离散化</translation>
    </message>
    <message>
      <source>Chain</source>
      <translation>链条</translation>
    </message>
    <message>
      <source>Friction on the loaded run</source>
      <translation>重载段摩擦</translation>
    </message>
    <message>
      <source>Friction on the return run</source>
      <translation>回空段摩擦</translation>
    </message>
    <message>
      <source>Friction model</source>
      <translation>摩擦模型</translation>
    </message>
    <message>
      <source>Chain and friction</source>
      <translation>链条与摩擦</translation>
    </message>
    <message>
      <source>upper</source>
      <translation>上链</translation>
    </message>
    <message>
      <source>return</source>
      <translation>回空段</translation>
    </message>
    <message>
      <source>{drive} motor</source>
      <translation>{drive}电动机</translation>
    </message>
    <message>
      <source>{drive} fluid coupler</source>
      <translation>{drive}液力偶合器</translation>
    </message>
    <message>
      <source>{drive} gearbox</source>
      <translation>{drive}减速器</translation>
    </message>
    <message>
      <source>{drive} sprocket</source>
      <translation>{drive}链轮</translation>
    </message>
    <message>
      <source>{drive} drive</source>
      <translation>{drive}驱动</translation>
    </message>
    <message>
      <source> (out of date: the design or scenario changed)</source>
      <translation>（已过期：设计或工况已更改）</translation>
    </message>
    <message>
      <source>Drives</source>
      <translation>驱动</translation>
    </message>
    <message>
      <source>Drive type</source>
      <translation>驱动类型</translation>
    </message>
    <message>
      <source>Hydraulic tail tensioner (none: a fixed tail)</source>
      <translation>机尾液压张紧装置（无：机尾固定）</translation>
    </message>
    <message>
      <source>Run</source>
      <translation>运行</translation>
    </message>
    <message>
      <source>Simulate the selected scenario (F5)</source>
      <translation>仿真所选工况 (F5)</translation>
    </message>
    <message>
      <source>Cancel</source>
      <translation>取消</translation>
    </message>
    <message>
      <source>Stop the run; what was computed is kept (Esc)</source>
      <translation>停止运行；保留已计算的结果 (Esc)</translation>
    </message>
    <message>
      <source>Places whose velocity and tension are plotted, each the control volume nearest to it: metres from the head along the face on the upper run, r… on the return run, comma separated (e.g. 0, 140, r28); empty = head, either side of the tail and the last volume</source>
      <translation>绘制速度和张力的位置，各取最近的控制体：上链为沿工作面距机头的米数，回空段写 r…，逗号分隔（如 0, 140, r28）；空 = 机头、机尾两侧及最后一个控制体</translation>
    </message>
    <message>
      <source>e.g. 0, 140, r28 (m)</source>
      <translation>如 0, 140, r28 (m)</translation>
    </message>
    <message>
      <source>Places plotted</source>
      <translation>绘制位置</translation>
    </message>
    <message>
      <source>places plotted = {text}: {problem}; give metres from the head, r… for the return run, comma separated (e.g. 0, 140, r28)</source>
      <translation>绘制位置 = {text}：{problem}；请给出距机头的米数，回空段写 r…，逗号分隔（如 0, 140, r28）</translation>
    </message>
    <message>
      <source>places plotted = {text}: none given</source>
      <translation>绘制位置 = {text}：未给出</translation>
    </message>
    <message>
      <source>{run} {x} m</source>
      <translation>{run} {x} m</translation>
    </message>
    <message>
      <source>Choose a scenario and press Run.</source>
      <translation>选择工况并点击“运行”。</translation>
    </message>
    <message>
      <source>Show a fast run over at least this much time, so its curves can be followed; 0 = as fast as it computes</source>
      <translation>计算很快时至少用这么长时间显示，以便观察曲线；0 = 按计算速度显示</translation>
    </message>
    <message>
      <source>Show over at least</source>
      <translation>显示时长至少</translation>
    </message>
    <message>
      <source>Starting {name}…</source>
      <translation>正在启动 {name}…</translation>
    </message>
    <message>
      <source>Long run</source>
      <translation>长时间运行</translation>
    </message>
    <message>
      <source>{name} will take a while: {estimate}. Run it?</source>
      <translation>{name} 需要较长时间：{estimate}。是否运行？</translation>
    </message>
    <message>
      <source> · about {left} s left</source>
      <translation> · 约剩 {left} s</translation>
    </message>
    <message>
      <source>Running {name}: t = {time} s of {duration} s</source>
      <translation>正在运行 {name}：t = {time} s / {duration} s</translation>
    </message>
    <message>
      <source>Finished {name}: {simulated} s simulated ({wall} s of computing). See stage 3 for the evaluation.</source>
      <translation>{name} 已完成：仿真 {simulated} s（计算耗时 {wall} s）。评价见阶段 3。</translation>
    </message>
    <message>
      <source> The {count} samples computed before are kept.</source>
      <translation> 之前计算的 {count} 个采样点已保留。</translation>
    </message>
    <message>
      <source>Run failed: {message}.</source>
      <translation>运行失败：{message}。</translation>
    </message>
    <message>
      <source>Cancelled before any samples were computed.</source>
      <translation>在计算出任何采样点之前已取消。</translation>
    </message>
    <message>
      <source>{message}; the {count} samples computed are kept (stage 3 can evaluate them).</source>
      <translation>{message}；已计算的 {count} 个采样点已保留（阶段 3 可对其评价）。</translation>
    </message>
    <message>
      <source>Fix the invalid input first: {problem}</source>
      <translation>请先修正无效输入：{problem}</translation>
    </message>
  </context>
  <context>
    <name>Stage3Page</name>
    <message>
      <source>Figure</source>
      <translation>指标</translation>
    </message>
    <message>
      <source>Value</source>
      <translation>数值</translation>
    </message>
    <message>
      <source>Unit</source>
      <translation>单位</translation>
    </message>
    <message>
      <source>Objective</source>
      <translation>目标</translation>
    </message>
    <message>
      <source>Result</source>
      <translation>结果</translation>
    </message>
    <message>
      <source>Margin</source>
      <translation>裕度</translation>
    </message>
    <message>
      <source>Detail</source>
      <translation>说明</translation>
    </message>
    <message>
      <source>Steady chain speed</source>
      <translation>稳态链速</translation>
    </message>
    <message>
      <source>Steady capacity</source>
      <translation>稳态运量</translation>
    </message>
    <message>
      <source>Head load share</source>
      <translation>机头功率分配</translation>
    </message>
    <message>
      <source>Maximum tension safety factor</source>
      <translation>最大张力安全系数</translation>
    </message>
    <message>
      <source>Minimum tension while running</source>
      <translation>运行中最小张力</translation>
    </message>
    <message>
      <source>Time to steady state</source>
      <translation>达到稳态的时间</translation>
    </message>
    <message>
      <source>Chain fatigue life</source>
      <translation>链条疲劳寿命</translation>
    </message>
    <message>
      <source>{drive} motor utilisation</source>
      <translation>{drive}电动机负载率</translation>
    </message>
    <message>
      <source>{drive} load share</source>
      <translation>{drive}功率分配</translation>
    </message>
    <message>
      <source>Mean chain speed</source>
      <translation>平均链速</translation>
    </message>
    <message>
      <source>Capacity at the head</source>
      <translation>机头运量</translation>
    </message>
    <message>
      <source>Tension F1 (entering the head)</source>
      <translation>张力 F1（机头趋入点）</translation>
    </message>
    <message>
      <source>Tension F(n/2) (leaving the tail)</source>
      <translation>张力 F(n/2)（机尾奔离点）</translation>
    </message>
    <message>
      <source>Tension F(n/2+1) (entering the tail)</source>
      <translation>张力 F(n/2+1)（机尾趋入点）</translation>
    </message>
    <message>
      <source>Tension Fn (leaving the head)</source>
      <translation>张力 Fn（机头奔离点）</translation>
    </message>
    <message>
      <source>Status</source>
      <translation>状态</translation>
    </message>
    <message>
      <source>Simulated time</source>
      <translation>仿真时长</translation>
    </message>
    <message>
      <source>Maximum tension</source>
      <translation>最大张力</translation>
    </message>
    <message>
      <source>  at element</source>
      <translation>  所在控制体</translation>
    </message>
    <message>
      <source>  at time</source>
      <translation>  出现时刻</translation>
    </message>
    <message>
      <source>Minimum tension</source>
      <translation>最小张力</translation>
    </message>
    <message>
      <source>{drive} motor power</source>
      <translation>{drive}电动机功率</translation>
    </message>
    <message>
      <source>Recordings and result stores (*.h5 *.hdf5);;All files (*)</source>
      <translation>监测记录与结果存储 (*.h5 *.hdf5);;所有文件 (*)</translation>
    </message>
    <message>
      <source>{drive} motor stability</source>
      <translation>{drive}电机稳定性</translation>
    </message>
    <message>
      <source>{drive} coupler heat</source>
      <translation>{drive}偶合器发热</translation>
    </message>
    <message>
      <source>{drive} motor speed</source>
      <translation>{drive}电动机转速</translation>
    </message>
    <message>
      <source>{drive} motor torque</source>
      <translation>{drive}电动机转矩</translation>
    </message>
    <message>
      <source>Load share of {drive}</source>
      <translation>{drive}功率分配</translation>
    </message>
    <message>
      <source>finished</source>
      <translation>已完成</translation>
    </message>
    <message>
      <source>cancelled</source>
      <translation>已取消</translation>
    </message>
    <message>
      <source>failed</source>
      <translation>失败</translation>
    </message>
    <message>
      <source>dol</source>
      <translation>直接起动</translation>
    </message>
    <message>
      <source>vfd</source>
      <translation>变频</translation>
    </message>
    <message>
      <source>cst</source>
      <translation>CST 可控起动</translation>
    </message>
    <message>
      <source>Drive types</source>
      <translation>驱动类型</translation>
    </message>
    <message>
      <source>{drive} motor, % of rated</source>
      <translation>{drive}电动机，占额定功率</translation>
    </message>
    <message>
      <source>Lowest motor speed after run-up, {drive}</source>
      <translation>起动后电动机最低转速，{drive}</translation>
    </message>
    <message>
      <source>Start time to 95 % of steady chain speed</source>
      <translation>达到稳态链速 95 % 的启动时间</translation>
    </message>
    <message>
      <source>Peak tension before the first event</source>
      <translation>第一个事件前的峰值张力</translation>
    </message>
    <message>
      <source>Energy drawn, {drive}</source>
      <translation>耗电量，{drive}</translation>
    </message>
    <message>
      <source>Energy drawn, all drives</source>
      <translation>耗电量，全部驱动</translation>
    </message>
    <message>
      <source>Load share error (steady, largest drive)</source>
      <translation>功率分配误差（稳态，偏差最大的驱动）</translation>
    </message>
    <message>
      <source>No run yet: run a scenario in stage 2.</source>
      <translation>尚无运行结果：请在阶段 2 运行工况。</translation>
    </message>
    <message>
      <source>Run evaluated</source>
      <translation>所评价的运行</translation>
    </message>
    <message>
      <source>Save design as scheme…</source>
      <translation>将设计保存为方案…</translation>
    </message>
    <message>
      <source>Store this project and its key figures as a design scheme in the catalog</source>
      <translation>将本项目及其关键指标作为设计方案存入部件库</translation>
    </message>
    <message>
      <source>Open recording or stored run…</source>
      <translation>打开监测记录或已存储的运行…</translation>
    </message>
    <message>
      <source>Evaluate a monitor recording or a stored run (an .h5 result store) of this project's conveyor as a run: figures, fatigue, comparison; saved with the project</source>
      <translation>将本项目输送机的监测记录或已存储的运行（.h5 结果存储）作为一次运行进行评价：指标、疲劳、对比；随项目保存</translation>
    </message>
    <message>
      <source>Objectives (edit to re-evaluate)</source>
      <translation>评价目标（修改后重新评价）</translation>
    </message>
    <message>
      <source>Open recording or stored run</source>
      <translation>打开监测记录或已存储的运行</translation>
    </message>
    <message>
      <source>Opening {file}…</source>
      <translation>正在打开 {file}…</translation>
    </message>
    <message>
      <source>Tension envelope along the loop</source>
      <translation>沿链环的张力包络</translation>
    </message>
    <message>
      <source>Tension</source>
      <translation>张力</translation>
    </message>
    <message>
      <source>Control volume (1 = head sprocket, n/2+1 = tail)</source>
      <translation>控制体（1 = 机头链轮，n/2+1 = 机尾）</translation>
    </message>
    <message>
      <source>maximum</source>
      <translation>最大值</translation>
    </message>
    <message>
      <source>minimum</source>
      <translation>最小值</translation>
    </message>
    <message>
      <source>breaking force / required safety factor</source>
      <translation>破断载荷 / 要求的安全系数</translation>
    </message>
    <message>
      <source>Compare runs</source>
      <translation>运行对比</translation>
    </message>
    <message>
      <source>Keep comparison in project</source>
      <translation>在项目中保存对比</translation>
    </message>
    <message>
      <source>Store the ticked runs' summaries in the project file (undoable)</source>
      <translation>将勾选运行的摘要保存到项目文件（可撤销）</translation>
    </message>
    <message>
      <source>Overlay</source>
      <translation>叠加曲线</translation>
    </message>
    <message>
      <source>Export table…</source>
      <translation>导出表格…</translation>
    </message>
    <message>
      <source>The comparison table as an Excel workbook or CSV</source>
      <translation>将对比表导出为 Excel 工作簿或 CSV</translation>
    </message>
    <message>
      <source>Tick the runs to compare (this session's runs, and runs kept in the project):</source>
      <translation>勾选要对比的运行（本次会话的运行及项目中保存的运行）：</translation>
    </message>
    <message>
      <source>earlier</source>
      <translation>较早</translation>
    </message>
    <message>
      <source>{name}  (kept in the project; an earlier run)</source>
      <translation>{name}  （已存于项目；较早的一次运行）</translation>
    </message>
    <message>
      <source>this session</source>
      <translation>本次会话</translation>
    </message>
    <message>
      <source>saved with the project</source>
      <translation>随项目保存</translation>
    </message>
    <message>
      <source>kept in the project</source>
      <translation>已存于项目</translation>
    </message>
    <message>
      <source>monitor recording</source>
      <translation>监测记录</translation>
    </message>
    <message>
      <source>stored run from a file</source>
      <translation>来自文件的已存储运行</translation>
    </message>
    <message>
      <source>; out of date: the design or scenario changed since</source>
      <translation>；已过期：此后设计或工况已更改</translation>
    </message>
    <message>
      <source>Choose a run.</source>
      <translation>请选择一次运行。</translation>
    </message>
    <message>
      <source>This run cannot be evaluated: {error}</source>
      <translation>无法评价此次运行：{error}</translation>
    </message>
    <message>
      <source> (run {status}: {message})</source>
      <translation>（运行{status}：{message}）</translation>
    </message>
    <message>
      <source>{name}: {passed} of {total} checks pass{partial}.</source>
      <translation>{name}：{total} 项校核中 {passed} 项通过{partial}。</translation>
    </message>
    <message>
      <source> Failing: {names}.</source>
      <translation> 未通过：{names}。</translation>
    </message>
    <message>
      <source> {count} not applicable to this run.</source>
      <translation> {count} 项不适用于本次运行。</translation>
    </message>
    <message>
      <source> A monitor recording ({where}): its tension is the monitor's estimate.</source>
      <translation> 监测记录（{where}）：其张力为监测系统的估计值。</translation>
    </message>
    <message>
      <source> A monitor recording: its tension is the monitor's estimate.</source>
      <translation> 监测记录：其张力为监测系统的估计值。</translation>
    </message>
    <message>
      <source> A stored run of scenario {scenario}, opened from its file.</source>
      <translation> 工况 {scenario} 的已存储运行，从其文件打开。</translation>
    </message>
    <message>
      <source>n/a</source>
      <translation>不适用</translation>
    </message>
    <message>
      <source>PASS</source>
      <translation>通过</translation>
    </message>
    <message>
      <source>FAIL</source>
      <translation>未通过</translation>
    </message>
    <message>
      <source>breaking force / {factor} = </source>
      <translation>破断载荷 / {factor} = </translation>
    </message>
    <message>
      <source>Compared runs: {signal}</source>
      <translation>运行对比：{signal}</translation>
    </message>
    <message>
      <source>Export comparison</source>
      <translation>导出对比</translation>
    </message>
  </context>
  <context>
    <name>StartDelayTable</name>
    <message>
      <source>Drive</source>
      <translation>驱动</translation>
    </message>
    <message>
      <source>Switch-on time (s)</source>
      <translation>合闸时间 (s)</translation>
    </message>
    <message>
      <source>When each drive's motor is switched on, s from the start (≥ 0); a jam or trip must come after the last</source>
      <translation>各驱动电动机的合闸时刻，自开始起的秒数（≥ 0）；卡链或跳闸须在最后一台合闸之后</translation>
    </message>
    <message>
      <source>{drive} switch-on time = {text}: not a number (s)</source>
      <translation>{drive}合闸时间 = {text}：不是数字 (s)</translation>
    </message>
  </context>
  <context>
    <name>StudyEditor</name>
    <message>
      <source>Study</source>
      <translation>研究</translation>
    </message>
    <message>
      <source>Edit study description</source>
      <translation>编辑研究说明</translation>
    </message>
    <message>
      <source>Edit base scenario</source>
      <translation>编辑基准工况</translation>
    </message>
    <message>
      <source>grid: every combination of the values</source>
      <translation>网格：取值的所有组合</translation>
    </message>
    <message>
      <source>Latin hypercube sample within the bounds</source>
      <translation>边界内的拉丁超立方抽样</translation>
    </message>
    <message>
      <source>Sobol sample within the bounds</source>
      <translation>边界内的 Sobol 抽样</translation>
    </message>
    <message>
      <source>Saltelli sample (Sobol sensitivity indices)</source>
      <translation>Saltelli 抽样（Sobol 敏感性指数）</translation>
    </message>
    <message>
      <source>Edit sampling</source>
      <translation>编辑抽样方式</translation>
    </message>
    <message>
      <source>Edit samples</source>
      <translation>编辑样本数</translation>
    </message>
    <message>
      <source>Share of each figure's variance per parameter</source>
      <translation>各参数对每个指标方差的贡献</translation>
    </message>
    <message>
      <source>Edit sensitivity</source>
      <translation>编辑敏感性分析</translation>
    </message>
    <message>
      <source>Description</source>
      <translation>说明</translation>
    </message>
    <message>
      <source>Base scenario</source>
      <translation>基准工况</translation>
    </message>
    <message>
      <source>Cases</source>
      <translation>工况</translation>
    </message>
    <message>
      <source>Sample points</source>
      <translation>样本点数</translation>
    </message>
    <message>
      <source>Sensitivity</source>
      <translation>敏感性</translation>
    </message>
    <message>
      <source>Varied parameters</source>
      <translation>变化的参数</translation>
    </message>
    <message>
      <source>Parameter</source>
      <translation>参数</translation>
    </message>
    <message>
      <source>Values (list)</source>
      <translation>取值（列表）</translation>
    </message>
    <message>
      <source>From</source>
      <translation>起</translation>
    </message>
    <message>
      <source>To</source>
      <translation>止</translation>
    </message>
    <message>
      <source>Step</source>
      <translation>步长</translation>
    </message>
    <message>
      <source>Points</source>
      <translation>点数</translation>
    </message>
    <message>
      <source>A list of values (separated by ; or spaces), or a range From … To by Step, or bounds From … To (for a sample or an optimisation; Points spreads a grid over them)</source>
      <translation>数值列表（以 ; 或空格分隔），或从“起”到“止”按“步长”的范围，或“起”…“止”的边界（用于抽样或优化；“点数”在其间均匀布点）</translation>
    </message>
    <message>
      <source>Vary a field…</source>
      <translation>变化一个字段…</translation>
    </message>
    <message>
      <source>Remove</source>
      <translation>移除</translation>
    </message>
    <message>
      <source>Figures collected from each run</source>
      <translation>每次运行采集的指标</translation>
    </message>
    <message>
      <source>Figure</source>
      <translation>指标</translation>
    </message>
    <message>
      <source>Drive</source>
      <translation>驱动</translation>
    </message>
    <message>
      <source>mean of both</source>
      <translation>两者平均</translation>
    </message>
    <message>
      <source>larger</source>
      <translation>较大者</translation>
    </message>
    <message>
      <source>Optimisation</source>
      <translation>优化</translation>
    </message>
    <message>
      <source>minimise</source>
      <translation>最小化</translation>
    </message>
    <message>
      <source>maximise</source>
      <translation>最大化</translation>
    </message>
    <message>
      <source>boundary of the feasible region (one parameter)</source>
      <translation>可行域边界（单参数）</translation>
    </message>
    <message>
      <source>bounded scalar search (one parameter)</source>
      <translation>有界标量搜索（单参数）</translation>
    </message>
    <message>
      <source>differential evolution</source>
      <translation>差分进化</translation>
    </message>
    <message>
      <source>Constraint on</source>
      <translation>约束对象</translation>
    </message>
    <message>
      <source>At least</source>
      <translation>不小于</translation>
    </message>
    <message>
      <source>At most</source>
      <translation>不大于</translation>
    </message>
    <message>
      <source>Add constraint</source>
      <translation>添加约束</translation>
    </message>
    <message>
      <source>Remove constraint</source>
      <translation>移除约束</translation>
    </message>
    <message>
      <source>Objective</source>
      <translation>目标</translation>
    </message>
    <message>
      <source>Method</source>
      <translation>方法</translation>
    </message>
    <message>
      <source>mean of all</source>
      <translation>全部平均</translation>
    </message>
    <message>
      <source>largest</source>
      <translation>最大者</translation>
    </message>
    <message>
      <source>Edit values of {what}</source>
      <translation>编辑 {what} 的取值</translation>
    </message>
    <message>
      <source>Vary {what}</source>
      <translation>变化 {what}</translation>
    </message>
    <message>
      <source>Stop varying {what}</source>
      <translation>不再改变 {what}</translation>
    </message>
    <message>
      <source>Edit study figures</source>
      <translation>编辑研究指标</translation>
    </message>
    <message>
      <source>Edit optimisation</source>
      <translation>编辑优化</translation>
    </message>
  </context>
  <context>
    <name>StudyList</name>
    <message>
      <source>Add</source>
      <translation>添加</translation>
    </message>
    <message>
      <source>Duplicate</source>
      <translation>复制</translation>
    </message>
    <message>
      <source>Rename…</source>
      <translation>重命名…</translation>
    </message>
    <message>
      <source>Delete</source>
      <translation>删除</translation>
    </message>
    <message>
      <source>study</source>
      <translation>研究</translation>
    </message>
    <message>
      <source>Add study {name}</source>
      <translation>添加研究 {name}</translation>
    </message>
    <message>
      <source>Duplicate study {name}</source>
      <translation>复制研究 {name}</translation>
    </message>
    <message>
      <source>Rename study</source>
      <translation>重命名研究</translation>
    </message>
    <message>
      <source>New name:</source>
      <translation>新名称：</translation>
    </message>
    <message>
      <source>Rename study {name}</source>
      <translation>重命名研究 {name}</translation>
    </message>
    <message>
      <source>Delete study {name}</source>
      <translation>删除研究 {name}</translation>
    </message>
  </context>
  <context>
    <name>StudyPage</name>
    <message>
      <source>Parquet table (*.parquet);;CSV table (*.csv);;Excel workbook (*.xlsx)</source>
      <translation>Parquet 表格 (*.parquet);;CSV 表格 (*.csv);;Excel 工作簿 (*.xlsx)</translation>
    </message>
    <message>
      <source>PNG image (*.png);;SVG drawing (*.svg)</source>
      <translation>PNG 图像 (*.png);;SVG 矢量图 (*.svg)</translation>
    </message>
    <message>
      <source>&lt;b&gt;Studies of the project&lt;/b&gt;</source>
      <translation>&lt;b&gt;项目的设计研究&lt;/b&gt;</translation>
    </message>
    <message>
      <source>Processes of the local pool</source>
      <translation>本地进程池的进程数</translation>
    </message>
    <message>
      <source>tcp://host:8786 or a scheduler file (empty: local pool)</source>
      <translation>tcp://主机:8786 或调度器文件（留空：本地进程池）</translation>
    </message>
    <message>
      <source>project's</source>
      <translation>项目设置</translation>
    </message>
    <message>
      <source>Control volumes of each run (0: the project's)</source>
      <translation>每次运行的控制体数（0：使用项目设置）</translation>
    </message>
    <message>
      <source>Run study</source>
      <translation>运行研究</translation>
    </message>
    <message>
      <source>Cancel</source>
      <translation>取消</translation>
    </message>
    <message>
      <source>%v of %m cases</source>
      <translation>%v / %m 个工况</translation>
    </message>
    <message>
      <source>Pick a study and press Run study.</source>
      <translation>选择一个研究并点击“运行研究”。</translation>
    </message>
    <message>
      <source>Local workers</source>
      <translation>本地进程数</translation>
    </message>
    <message>
      <source>or Dask scheduler</source>
      <translation>或 Dask 调度器</translation>
    </message>
    <message>
      <source>Control volumes</source>
      <translation>控制体数</translation>
    </message>
    <message>
      <source>Double-click a case to open it as a run in stages 2 and 3</source>
      <translation>双击工况，将其作为一次运行在阶段 2 和 3 中打开</translation>
    </message>
    <message>
      <source>Export table…</source>
      <translation>导出表格…</translation>
    </message>
    <message>
      <source>Export plot…</source>
      <translation>导出图表…</translation>
    </message>
    <message>
      <source>Case</source>
      <translation>工况</translation>
    </message>
    <message>
      <source>Status</source>
      <translation>状态</translation>
    </message>
    <message>
      <source>Message</source>
      <translation>信息</translation>
    </message>
    <message>
      <source>Wall time (s)</source>
      <translation>耗时 (s)</translation>
    </message>
    <message>
      <source>ok</source>
      <translation>正常</translation>
    </message>
    <message>
      <source>failed</source>
      <translation>失败</translation>
    </message>
    <message>
      <source>worker lost</source>
      <translation>工作进程丢失</translation>
    </message>
    <message>
      <source>cancelled</source>
      <translation>已取消</translation>
    </message>
    <message>
      <source> (cached)</source>
      <translation>（来自缓存）</translation>
    </message>
    <message>
      <source>, optimisation</source>
      <translation>，优化</translation>
    </message>
    <message>
      <source>Fix the marked inputs first.</source>
      <translation>请先修正标记的输入。</translation>
    </message>
    <message>
      <source>The study cannot run: {message}</source>
      <translation>研究无法运行：{message}</translation>
    </message>
    <message>
      <source>Connecting to the Dask scheduler {address}…</source>
      <translation>正在连接 Dask 调度器 {address}…</translation>
    </message>
    <message>
      <source>Running {name} ({count} cases)…</source>
      <translation>正在运行 {name}（{count} 个工况）…</translation>
    </message>
    <message>
      <source>Long study</source>
      <translation>耗时较长的研究</translation>
    </message>
    <message>
      <source>{name}: {estimate}. Run it?</source>
      <translation>{name}：{estimate}。是否运行？</translation>
    </message>
    <message>
      <source>Cancelling: waiting for the cases under way…</source>
      <translation>正在取消：等待进行中的工况…</translation>
    </message>
    <message>
      <source>time left unknown</source>
      <translation>剩余时间未知</translation>
    </message>
    <message>
      <source>about {s} s left</source>
      <translation>约剩 {s} 秒</translation>
    </message>
    <message>
      <source>{done} of {total} cases, {failed} failed, {cached} from the cache; {left}</source>
      <translation>{total} 个工况中 {done} 个完成，失败 {failed} 个，{cached} 个来自缓存；{left}</translation>
    </message>
    <message>
      <source>Cancelled: {done} of {total} cases finished, {failed} failed.</source>
      <translation>已取消：{total} 个工况中完成 {done} 个，失败 {failed} 个。</translation>
    </message>
    <message>
      <source>Finished: {done} of {total} cases, {failed} failed, in {s} s.</source>
      <translation>已完成：{total} 个工况中 {done} 个，失败 {failed} 个，用时 {s} 秒。</translation>
    </message>
    <message>
      <source>Cannot reach the Dask scheduler {address}: {message}</source>
      <translation>无法连接 Dask 调度器 {address}：{message}</translation>
    </message>
    <message>
      <source>The study stopped: {message}</source>
      <translation>研究已中止：{message}</translation>
    </message>
    <message>
      <source>No case meets the constraints.</source>
      <translation>没有工况满足约束。</translation>
    </message>
    <message>
      <source>Best case {case}: {values}.</source>
      <translation>最佳工况 {case}：{values}。</translation>
    </message>
    <message>
      <source>Optimisation: {message}.</source>
      <translation>优化：{message}。</translation>
    </message>
    <message>
      <source>{count} cases violate a constraint.</source>
      <translation>{count} 个工况违反约束。</translation>
    </message>
    <message>
      <source>Variance of {figure}: {shares}.</source>
      <translation>{figure} 的方差构成：{shares}。</translation>
    </message>
    <message>
      <source>Run the study first: there is no result to export.</source>
      <translation>请先运行研究：没有可导出的结果。</translation>
    </message>
    <message>
      <source>Export study table</source>
      <translation>导出研究结果表</translation>
    </message>
    <message>
      <source>Export study plot</source>
      <translation>导出研究图表</translation>
    </message>
    <message>
      <source>Written {file}.</source>
      <translation>已写入 {file}。</translation>
    </message>
    <message>
      <source>A simulation is running: open the case when it ends.</source>
      <translation>仿真正在运行：请在其结束后打开该工况。</translation>
    </message>
    <message>
      <source>Case {case} cannot run: {message}</source>
      <translation>工况 {case} 无法运行：{message}</translation>
    </message>
    <message>
      <source>Simulating {name}: see stages 2 and 3.</source>
      <translation>正在仿真 {name}：见阶段 2 和 3。</translation>
    </message>
  </context>
  <context>
    <name>TargetDialog</name>
    <message>
      <source>Add a target figure</source>
      <translation>添加目标指标</translation>
    </message>
    <message>
      <source>Scenario</source>
      <translation>工况</translation>
    </message>
    <message>
      <source>Figure</source>
      <translation>指标</translation>
    </message>
    <message>
      <source>Drive</source>
      <translation>驱动</translation>
    </message>
    <message>
      <source>Control volume</source>
      <translation>控制体</translation>
    </message>
    <message>
      <source>After</source>
      <translation>起始时间</translation>
    </message>
    <message>
      <source>Target value</source>
      <translation>目标值</translation>
    </message>
    <message>
      <source>Tolerance (its weight)</source>
      <translation>容差（即其权重）</translation>
    </message>
  </context>
  <context>
    <name>TensionSurface</name>
    <message>
      <source>Tension</source>
      <translation>张力</translation>
    </message>
    <message>
      <source>Tension (kN), bin peak</source>
      <translation>张力 (kN)，时间段峰值</translation>
    </message>
    <message>
      <source>Speed</source>
      <translation>速度</translation>
    </message>
    <message>
      <source>Speed (m/s), bin mean</source>
      <translation>速度 (m/s)，时间段均值</translation>
    </message>
  </context>
  <context>
    <name>TensionSurfacePanel</name>
    <message>
      <source>Tension surface (time × place along the loop)</source>
      <translation>张力分布图（时间 × 沿链环位置）</translation>
    </message>
    <message>
      <source>Export PNG…</source>
      <translation>导出 PNG…</translation>
    </message>
    <message>
      <source>Export CSV…</source>
      <translation>导出 CSV…</translation>
    </message>
    <message>
      <source>No run evaluated yet.</source>
      <translation>尚未评价任何运行。</translation>
    </message>
    <message>
      <source>Chain tension over time and place</source>
      <translation>链条张力随时间与位置的分布</translation>
    </message>
    <message>
      <source>Place along the loop from the head</source>
      <translation>自机头起沿链环的位置</translation>
    </message>
    <message>
      <source>Time</source>
      <translation>时间</translation>
    </message>
    <message>
      <source>tail sprocket (tensioner)</source>
      <translation>机尾链轮（张紧装置）</translation>
    </message>
    <message>
      <source>jam</source>
      <translation>卡链</translation>
    </message>
    <message>
      <source>jam caught</source>
      <translation>卡链发生</translation>
    </message>
    <message>
      <source>Tail tensioner</source>
      <translation>机尾张紧装置</translation>
    </message>
    <message>
      <source>tail sprocket</source>
      <translation>机尾链轮</translation>
    </message>
    <message>
      <source>Extension</source>
      <translation>伸出量</translation>
    </message>
    <message>
      <source>cylinder extension</source>
      <translation>油缸伸出量</translation>
    </message>
    <message>
      <source>Show</source>
      <translation>显示</translation>
    </message>
    <message>
      <source>Chain {signal} over time and place: {scenario}</source>
      <translation>链条{signal}随时间与位置的分布：{scenario}</translation>
    </message>
    <message>
      <source>{samples} samples drawn in {rows} time bins of {bin:.3g} s; {places} places along the {loop:g} m loop (the tail sprocket at {tail:g} m).</source>
      <translation>{samples} 个采样点，绘于 {rows} 个时间段（每段 {bin:.3g} s）；沿 {loop:g} m 链环共 {places} 个位置（机尾链轮位于 {tail:g} m）。</translation>
    </message>
    <message>
      <source> Steady tail slack tension {0:.1f} kN.</source>
      <translation> 稳态机尾松边张力 {0:.1f} kN。</translation>
    </message>
    <message>
      <source> Tensioner stroke used {0:.0f} mm, peak pressure {1:.0f} bar.</source>
      <translation> 张紧装置已用行程 {0:.0f} mm，峰值压力 {1:.0f} bar。</translation>
    </message>
    <message>
      <source> Strands a / b carry {0:.0f} / {1:.0f} %; the highest strand tension is {2:.0f} kN, a safety factor of {3:.2f} on one strand's breaking force.</source>
      <translation> 链股 a / b 分别承担 {0:.0f} / {1:.0f} %；最大单股张力 {2:.0f} kN，相对单股破断载荷的安全系数为 {3:.2f}。</translation>
    </message>
    <message>
      <source>Export tension surface</source>
      <translation>导出张力分布图</translation>
    </message>
    <message>
      <source>PNG image (*.png)</source>
      <translation>PNG 图像 (*.png)</translation>
    </message>
    <message>
      <source>CSV table (*.csv)</source>
      <translation>CSV 表格 (*.csv)</translation>
    </message>
  </context>
  <context>
    <name>calibrate</name>
    <message>
      <source>Both drives</source>
      <translation>两个驱动</translation>
    </message>
    <message>
      <source>All drives</source>
      <translation>全部驱动</translation>
    </message>
    <message>
      <source>{drive} drive</source>
      <translation>{drive}驱动</translation>
    </message>
    <message>
      <source>Factor on the coupler's whole λ(i) curve</source>
      <translation>耦合器整条 λ(i) 曲线的系数</translation>
    </message>
    <message>
      <source>Factor on the coupler's stall end λ(0)</source>
      <translation>耦合器失速端 λ(0) 的系数</translation>
    </message>
    <message>
      <source>conveyor</source>
      <translation>输送机</translation>
    </message>
    <message>
      <source>material</source>
      <translation>物料</translation>
    </message>
    <message>
      <source>chain</source>
      <translation>链条</translation>
    </message>
    <message>
      <source>friction</source>
      <translation>摩擦</translation>
    </message>
    <message>
      <source>loaded run</source>
      <translation>重载段</translation>
    </message>
    <message>
      <source>return run</source>
      <translation>回程段</translation>
    </message>
    <message>
      <source>motor</source>
      <translation>电动机</translation>
    </message>
    <message>
      <source>fluid coupler</source>
      <translation>液力耦合器</translation>
    </message>
    <message>
      <source>gearbox</source>
      <translation>减速器</translation>
    </message>
    <message>
      <source>sprocket</source>
      <translation>链轮</translation>
    </message>
    <message>
      <source>Steady chain speed</source>
      <translation>稳态链速</translation>
    </message>
    <message>
      <source>Steady capacity</source>
      <translation>稳态运量</translation>
    </message>
    <message>
      <source>Steady motor power</source>
      <translation>稳态电动机功率</translation>
    </message>
    <message>
      <source>Steady motor power, share of rated</source>
      <translation>稳态电动机功率占额定的比例</translation>
    </message>
    <message>
      <source>Steady head load share</source>
      <translation>稳态机头负载分配</translation>
    </message>
    <message>
      <source>Steady tension of a volume</source>
      <translation>某控制体的稳态张力</translation>
    </message>
    <message>
      <source>Highest tension</source>
      <translation>最大张力</translation>
    </message>
    <message>
      <source>Lowest tension</source>
      <translation>最小张力</translation>
    </message>
    <message>
      <source>Highest tension of a volume</source>
      <translation>某控制体的最大张力</translation>
    </message>
    <message>
      <source>Highest motor torque</source>
      <translation>电动机最大转矩</translation>
    </message>
    <message>
      <source>Highest motor power</source>
      <translation>电动机最大功率</translation>
    </message>
    <message>
      <source>Lowest motor speed once run up</source>
      <translation>起动后电动机最低转速</translation>
    </message>
    <message>
      <source>Final chain speed</source>
      <translation>最终链速</translation>
    </message>
    <message>
      <source>Highest motor torque after a time</source>
      <translation>某时刻后电动机最大转矩</translation>
    </message>
    <message>
      <source>Highest motor power after a time</source>
      <translation>某时刻后电动机最大功率</translation>
    </message>
    <message>
      <source>{statistic} of {signal} from {start:g} s</source>
      <translation>{signal} 自 {start:g} s 起的 {statistic}</translation>
    </message>
    <message>
      <source>measured series {file}</source>
      <translation>实测序列 {file}</translation>
    </message>
    <message>
      <source>Converged</source>
      <translation>已收敛</translation>
    </message>
    <message>
      <source>Stopped at the most iterations</source>
      <translation>已达最大迭代次数而停止</translation>
    </message>
    <message>
      <source>Cancelled</source>
      <translation>已取消</translation>
    </message>
    <message>
      <source>Not converged</source>
      <translation>未收敛</translation>
    </message>
    <message>
      <source>Parameter</source>
      <translation>参数</translation>
    </message>
    <message>
      <source>Fitted</source>
      <translation>拟合值</translation>
    </message>
    <message>
      <source>± standard error</source>
      <translation>± 标准误差</translation>
    </message>
    <message>
      <source>Unit</source>
      <translation>单位</translation>
    </message>
    <message>
      <source>Start</source>
      <translation>初值</translation>
    </message>
    <message>
      <source>Bounds</source>
      <translation>边界</translation>
    </message>
    <message>
      <source>Target</source>
      <translation>目标</translation>
    </message>
    <message>
      <source>Target value</source>
      <translation>目标值</translation>
    </message>
    <message>
      <source>Model</source>
      <translation>模型</translation>
    </message>
    <message>
      <source>Residual</source>
      <translation>残差</translation>
    </message>
    <message>
      <source>Residual / tolerance</source>
      <translation>残差 / 容差</translation>
    </message>
    <message>
      <source>refused</source>
      <translation>拒绝</translation>
    </message>
    <message>
      <source>merged</source>
      <translation>合并</translation>
    </message>
    <message>
      <source>Lower</source>
      <translation>下限</translation>
    </message>
    <message>
      <source>Upper</source>
      <translation>上限</translation>
    </message>
    <message>
      <source>Plausible range</source>
      <translation>合理范围</translation>
    </message>
    <message>
      <source>Path</source>
      <translation>路径</translation>
    </message>
    <message>
      <source>write the range as low – high</source>
      <translation>请按 下限 – 上限 的格式填写范围</translation>
    </message>
    <message>
      <source>Scenario</source>
      <translation>工况</translation>
    </message>
    <message>
      <source>Figure</source>
      <translation>指标</translation>
    </message>
    <message>
      <source>Value</source>
      <translation>数值</translation>
    </message>
    <message>
      <source>Tolerance</source>
      <translation>容差</translation>
    </message>
    <message>
      <source>Iteration</source>
      <translation>迭代</translation>
    </message>
    <message>
      <source>Cost</source>
      <translation>代价</translation>
    </message>
    <message>
      <source>Engine runs</source>
      <translation>仿真次数</translation>
    </message>
    <message>
      <source>Time (s)</source>
      <translation>时间 (s)</translation>
    </message>
    <message>
      <source>Fitted values</source>
      <translation>拟合值</translation>
    </message>
    <message>
      <source>Residuals</source>
      <translation>残差</translation>
    </message>
    <message>
      <source>Correlation</source>
      <translation>相关系数</translation>
    </message>
    <message>
      <source>&lt;b&gt;Result&lt;/b&gt;</source>
      <translation>&lt;b&gt;结果&lt;/b&gt;</translation>
    </message>
    <message>
      <source>Targets and the model</source>
      <translation>目标与模型</translation>
    </message>
    <message>
      <source>(model − target) / tolerance</source>
      <translation>(模型 − 目标) / 容差</translation>
    </message>
    <message>
      <source>target ± tolerance (band)</source>
      <translation>目标 ± 容差（带）</translation>
    </message>
    <message>
      <source>model</source>
      <translation>模型</translation>
    </message>
    <message>
      <source>Cost per iteration</source>
      <translation>每次迭代的代价</translation>
    </message>
    <message>
      <source>Cost ½ Σ (residual / tolerance)²</source>
      <translation>代价 ½ Σ (残差 / 容差)²</translation>
    </message>
    <message>
      <source>cost</source>
      <translation>代价</translation>
    </message>
    <message>
      <source>No result yet.</source>
      <translation>尚无结果。</translation>
    </message>
    <message>
      <source>{status} at {date}: cost {cost:.4g}, {iterations} iterations, {runs} engine runs, {t:.0f} s</source>
      <translation>{status}，{date}：代价 {cost:.4g}，{iterations} 次迭代，{runs} 次仿真，{t:.0f} s</translation>
    </message>
    <message>
      <source>{independent} independent targets of {targets} for {parameters} parameters: {dof} degrees of freedom</source>
      <translation>{targets} 个目标中有 {independent} 个独立目标，对应 {parameters} 个参数：自由度 {dof}</translation>
    </message>
    <message>
      <source>Warning: {w}</source>
      <translation>警告：{w}</translation>
    </message>
    <message>
      <source> (on a bound)</source>
      <translation>（位于边界）</translation>
    </message>
    <message>
      <source>mismatch, wants {wanted}</source>
      <translation>模型失配，需要 {wanted}</translation>
    </message>
    <message>
      <source>{name} ({action})</source>
      <translation>{name}（{action}）</translation>
    </message>
  </context>
  <context>
    <name>forms</name>
    <message>
      <source> and </source>
      <translation> 且 </translation>
    </message>
    <message>
      <source>allowed {limits} {unit}</source>
      <translation>允许范围 {limits} {unit}</translation>
    </message>
    <message>
      <source>not numbers separated by commas</source>
      <translation>不是以逗号分隔的数字</translation>
    </message>
    <message>
      <source>not a whole number</source>
      <translation>不是整数</translation>
    </message>
    <message>
      <source>not a number</source>
      <translation>不是数字</translation>
    </message>
  </context>
  <context>
    <name>measured</name>
    <message>
      <source>{drive} motor power</source>
      <translation>{drive}电动机功率</translation>
    </message>
    <message>
      <source>{drive} motor speed</source>
      <translation>{drive}电动机转速</translation>
    </message>
    <message>
      <source>{drive} motor torque</source>
      <translation>{drive}电动机转矩</translation>
    </message>
    <message>
      <source>{drive} stator current</source>
      <translation>{drive}定子电流</translation>
    </message>
    <message>
      <source>Mean chain speed</source>
      <translation>平均链速</translation>
    </message>
    <message>
      <source>Capacity at the head</source>
      <translation>机头运量</translation>
    </message>
    <message>
      <source>Chain tension of a volume</source>
      <translation>某控制体的链条张力</translation>
    </message>
    <message>
      <source>Chain velocity of a volume</source>
      <translation>某控制体的链速</translation>
    </message>
    <message>
      <source>measured {column}</source>
      <translation>实测 {column}</translation>
    </message>
  </context>
  <context>
    <name>plots</name>
    <message>
      <source>Time</source>
      <translation>时间</translation>
    </message>
    <message>
      <source>Export plot (PNG or SVG)…</source>
      <translation>导出图表（PNG 或 SVG）…</translation>
    </message>
    <message>
      <source>Export plot</source>
      <translation>导出图表</translation>
    </message>
    <message>
      <source>Motor speed</source>
      <translation>电动机转速</translation>
    </message>
    <message>
      <source>Speed</source>
      <translation>转速</translation>
    </message>
    <message>
      <source>Motor torque</source>
      <translation>电动机转矩</translation>
    </message>
    <message>
      <source>Torque</source>
      <translation>转矩</translation>
    </message>
    <message>
      <source>Motor power</source>
      <translation>电动机功率</translation>
    </message>
    <message>
      <source>Power</source>
      <translation>功率</translation>
    </message>
    <message>
      <source>Fluid coupler speeds</source>
      <translation>液力偶合器转速</translation>
    </message>
    <message>
      <source>Chain velocity of chosen volumes</source>
      <translation>所选控制体的链速</translation>
    </message>
    <message>
      <source>Velocity</source>
      <translation>速度</translation>
    </message>
    <message>
      <source>Chain tension of chosen volumes</source>
      <translation>所选控制体的链条张力</translation>
    </message>
    <message>
      <source>Tension</source>
      <translation>张力</translation>
    </message>
    <message>
      <source>Stator current (dq drives)</source>
      <translation>定子电流（dq 驱动）</translation>
    </message>
    <message>
      <source>Current, RMS envelope</source>
      <translation>电流有效值包络</translation>
    </message>
    <message>
      <source>Electrical input power (dq drives)</source>
      <translation>输入电功率（dq 驱动）</translation>
    </message>
    <message>
      <source>Capacity at the head</source>
      <translation>机头运量</translation>
    </message>
    <message>
      <source>Capacity</source>
      <translation>运量</translation>
    </message>
    <message>
      <source>{0} impeller</source>
      <translation>{0}泵轮</translation>
    </message>
    <message>
      <source>Head</source>
      <translation>机头</translation>
    </message>
    <message>
      <source>Tail</source>
      <translation>机尾</translation>
    </message>
    <message>
      <source>{end} {number}</source>
      <translation>{end}{number}</translation>
    </message>
    <message>
      <source>{0} turbine</source>
      <translation>{0}涡轮</translation>
    </message>
    <message>
      <source>at the head discharge</source>
      <translation>机头卸载处</translation>
    </message>
    <message>
      <source>volume {0}</source>
      <translation>控制体 {0}</translation>
    </message>
  </context>
  <context>
    <name>study</name>
    <message>
      <source>both drives</source>
      <translation>两个驱动</translation>
    </message>
    <message>
      <source>all drives</source>
      <translation>全部驱动</translation>
    </message>
    <message>
      <source>Tail tension (steady, leaving the tail)</source>
      <translation>机尾张力（稳态，离开机尾处）</translation>
    </message>
    <message>
      <source>Maximum chain tension</source>
      <translation>最大链条张力</translation>
    </message>
    <message>
      <source>Minimum chain tension</source>
      <translation>最小链条张力</translation>
    </message>
    <message>
      <source>Minimum running tension</source>
      <translation>运行时最小张力</translation>
    </message>
    <message>
      <source>Safety factor at the maximum tension</source>
      <translation>最大张力下的安全系数</translation>
    </message>
    <message>
      <source>Chain fatigue life</source>
      <translation>链条疲劳寿命</translation>
    </message>
    <message>
      <source>Steady chain speed</source>
      <translation>稳态链速</translation>
    </message>
    <message>
      <source>Steady capacity</source>
      <translation>稳态运量</translation>
    </message>
    <message>
      <source>Head drive's share of the load</source>
      <translation>机头驱动的负载分担</translation>
    </message>
    <message>
      <source>Time to steady running</source>
      <translation>达到稳态运行的时间</translation>
    </message>
    <message>
      <source>Steady motor power, share of rated</source>
      <translation>稳态电机功率占额定功率的比例</translation>
    </message>
    <message>
      <source>Steady motor power</source>
      <translation>稳态电机功率</translation>
    </message>
    <message>
      <source>Maximum motor torque</source>
      <translation>电机最大转矩</translation>
    </message>
    <message>
      <source>off</source>
      <translation>关</translation>
    </message>
    <message>
      <source>on</source>
      <translation>开</translation>
    </message>
    <message>
      <source>best</source>
      <translation>最佳</translation>
    </message>
    <message>
      <source>{parameter}: {state}</source>
      <translation>{parameter}：{state}</translation>
    </message>
    <message>
      <source>{file}: use .png or .svg</source>
      <translation>{file}：请使用 .png 或 .svg</translation>
    </message>
  </context>
  <context>
    <name>fields</name>
    <message>
      <source>'dol' (motor on the supply, with or without coupler as the scenario says), 'vfd' (frequency converter) or 'cst' (controlled-start transmission)</source>
      <translation>'dol'（电动机直接接电网，是否带液力偶合器按工况设定）、'vfd'（变频器）或 'cst'（可控启动传动装置）</translation>
    </message>
    <message>
      <source>A duty cycle: the shearer's pattern repeated, e.g. a shift (needs shearer loading)</source>
      <translation>工作循环：重复采煤机的作业模式，例如一个班次（需采用采煤机装载）</translation>
    </message>
    <message>
      <source>A follower's clutch torque set as a share of its master's</source>
      <translation>从机离合器转矩设定值占其主机转矩的比例</translation>
    </message>
    <message>
      <source>A follower's control: 'torque' (the master's torque × share) or 'droop' (own speed control, the speed set falling with torque)</source>
      <translation>从机的控制方式：'torque'（主机转矩 × 份额）或 'droop'（自身速度控制，速度设定值随转矩下降）</translation>
    </message>
    <message>
      <source>A jam (an obstacle catches the chain at a place on the loop)</source>
      <translation>卡链（障碍物在链环某处卡住链条）</translation>
    </message>
    <message>
      <source>A shift as one scenario: the shearer's pattern (cut to the head, cut back, idle) repeated (needs loading.mode 'shearer')</source>
      <translation>以一个工况模拟一个班次：重复采煤机的作业模式（向机头割煤、返回割煤、停机等待）（需 loading.mode 为 'shearer'）</translation>
    </message>
    <message>
      <source>A study figure's name or a parameter's path</source>
      <translation>研究指标的名称或参数的路径</translation>
    </message>
    <message>
      <source>A torque follower's torque set as a share of its master's motor torque</source>
      <translation>转矩从机的转矩设定值占其主机电动机转矩的比例</translation>
    </message>
    <message>
      <source>A vocabulary figure (afc_studio.study.figures) or a run-summary path such as steady.chain_speed_m_s or extremes.motor_max_power_kW[0]; empty = the name</source>
      <translation>词汇表中的指标（afc_studio.study.figures）或运行摘要路径，如 steady.chain_speed_m_s 或 extremes.motor_max_power_kW[0]；空 = 取名称</translation>
    </message>
    <message>
      <source>Accepted RMS deviation, in the column's unit</source>
      <translation>允许的均方根偏差，单位同该列</translation>
    </message>
    <message>
      <source>Accepted deviation; residuals are divided by it</source>
      <translation>允许偏差；残差除以该值</translation>
    </message>
    <message>
      <source>Accumulator gas volume at the set pretension (pressure mode)</source>
      <translation>设定预紧力下蓄能器的气体容积（压力模式）</translation>
    </message>
    <message>
      <source>Action</source>
      <translation>处理</translation>
    </message>
    <message>
      <source>Active (turbine) diameter D</source>
      <translation>有效（涡轮）直径 D</translation>
    </message>
    <message>
      <source>Advance step a of the face per push-over</source>
      <translation>每次推溜的工作面推进步距 a</translation>
    </message>
    <message>
      <source>Allowed deviation of the head's load share from the power ratio K</source>
      <translation>机头功率分配相对功率比 K 的允许偏差</translation>
    </message>
    <message>
      <source>Allowed deviation of the selected drives' chain speed from the target</source>
      <translation>所选驱动的链速相对目标值的允许偏差</translation>
    </message>
    <message>
      <source>Amplitude of the pan line's undulation about the mean angle</source>
      <translation>中部槽起伏相对平均倾角的幅值</translation>
    </message>
    <message>
      <source>Approved by</source>
      <translation>批准</translation>
    </message>
    <message>
      <source>Axial stiffness EA of all strands together</source>
      <translation>全部链股的轴向刚度 EA</translation>
    </message>
    <message>
      <source>Bulk mass per metre of the loaded run at full load</source>
      <translation>满载时重载段每米物料质量</translation>
    </message>
    <message>
      <source>Bulk modulus of the oil closed in the cylinder (automatic mode)</source>
      <translation>封闭在油缸内油液的体积弹性模量（自动模式）</translation>
    </message>
    <message>
      <source>Bulk on the loaded run</source>
      <translation>重载段物料</translation>
    </message>
    <message>
      <source>Bulk on the loaded run at the start</source>
      <translation>起始时重载段上的物料</translation>
    </message>
    <message>
      <source>CST clutch settings; none = the defaults</source>
      <translation>CST 离合器设置；无 = 默认值</translation>
    </message>
    <message>
      <source>CSV file, relative to the project file</source>
      <translation>CSV 文件，相对于项目文件的路径</translation>
    </message>
    <message>
      <source>Catalog designation</source>
      <translation>产品型号</translation>
    </message>
    <message>
      <source>Catalog designation of the CST gearbox</source>
      <translation>CST 传动装置的产品型号</translation>
    </message>
    <message>
      <source>Catalog designation of the converter</source>
      <translation>变频器的产品型号</translation>
    </message>
    <message>
      <source>Chain arrangement it takes (single-centre, twin, double-centre); empty = any of its strand count</source>
      <translation>适用的链条布置（中单链、边双链、中双链）；空 = 该股数的任意布置</translation>
    </message>
    <message>
      <source>Chain designation</source>
      <translation>链条规格</translation>
    </message>
    <message>
      <source>Chain link pitch p it takes</source>
      <translation>适配的链环节距 p</translation>
    </message>
    <message>
      <source>Chain model: one equivalent strand, or two strands coupled at every flight (each with its own stiffness and length)</source>
      <translation>链条模型：一根等效链股，或在每块刮板处耦合的两根链股（各有其刚度和长度）</translation>
    </message>
    <message>
      <source>Chain pretension at standstill</source>
      <translation>停机时的链条预紧力</translation>
    </message>
    <message>
      <source>Chain speed</source>
      <translation>链速</translation>
    </message>
    <message>
      <source>Chain speed aimed at by the drive selection</source>
      <translation>驱动选型的目标链速</translation>
    </message>
    <message>
      <source>Chain strands it takes</source>
      <translation>适配的链条股数</translation>
    </message>
    <message>
      <source>Chain wire diameter d it takes</source>
      <translation>适配的链条棒料直径 d</translation>
    </message>
    <message>
      <source>Chain with scrapers, per metre of loop</source>
      <translation>链条及刮板每米质量</translation>
    </message>
    <message>
      <source>Checked by</source>
      <translation>校核</translation>
    </message>
    <message>
      <source>Chordal action: the chain speed pulses with the sprocket's angle over each link pitch, 2z links per turn of z pockets (pitch radius between r·cos(π/2z) and r)</source>
      <translation>多边形效应：链速随链轮转角在每个链环节距内脉动，z 个链窝每转啮合 2z 个链环（节圆半径在 r·cos(π/2z) 与 r 之间变化）</translation>
    </message>
    <message>
      <source>Closed loop's gain: full pressures per rated chain speed (or rated torque) of error</source>
      <translation>闭环增益：每单位额定链速（或额定转矩）偏差对应的满压力倍数</translation>
    </message>
    <message>
      <source>Closed loop's integral time</source>
      <translation>闭环积分时间</translation>
    </message>
    <message>
      <source>Clutch pressure: 'ramp' (rises over the ramp time) or 'speed' (closed loop on the chain speed following a ramp); a follower closes its loop on load share</source>
      <translation>离合器压力：'ramp'（在斜坡时间内升高）或 'speed'（按斜坡链速参考闭环控制）；从机按负载分配闭环控制</translation>
    </message>
    <message>
      <source>Column</source>
      <translation>列</translation>
    </message>
    <message>
      <source>Column name in the CSV file</source>
      <translation>CSV 文件中的列名</translation>
    </message>
    <message>
      <source>Column name, e.g. tail_tension_kN</source>
      <translation>列名，如 tail_tension_kN</translation>
    </message>
    <message>
      <source>Column of time in s</source>
      <translation>时间列（s）</translation>
    </message>
    <message>
      <source>Components the user chose by hand in stage 1's catalog selection: part (chain, head.motor, tail.gearbox, …) → catalog name; every other part is picked by the selection's rules</source>
      <translation>用户在阶段 1 样本选型中手动选定的部件：部件（chain、head.motor、tail.gearbox 等）→ 样本型号；其余部件按选型规则选取</translation>
    </message>
    <message>
      <source>Control mode</source>
      <translation>控制模式</translation>
    </message>
    <message>
      <source>Control volume of a per-volume signal</source>
      <translation>逐控制体信号的控制体编号</translation>
    </message>
    <message>
      <source>Control volumes in the chain loop (even)</source>
      <translation>链环的控制体数（偶数）</translation>
    </message>
    <message>
      <source>Control volumes n in the chain loop (even, 8–2000)</source>
      <translation>链环的控制体数 n（偶数，8–2000）</translation>
    </message>
    <message>
      <source>Converter efficiency</source>
      <translation>变频器效率</translation>
    </message>
    <message>
      <source>Converter settings; none = the defaults</source>
      <translation>变频器设置；无 = 默认值</translation>
    </message>
    <message>
      <source>Converter's torque limit, share of the motor's rated torque</source>
      <translation>变频器转矩限值，占电动机额定转矩的比例</translation>
    </message>
    <message>
      <source>Conveying length</source>
      <translation>输送长度</translation>
    </message>
    <message>
      <source>Conveying length along the face</source>
      <translation>沿工作面的输送长度</translation>
    </message>
    <message>
      <source>Conveyor type designation</source>
      <translation>输送机型号</translation>
    </message>
    <message>
      <source>Count</source>
      <translation>点数</translation>
    </message>
    <message>
      <source>Coupler</source>
      <translation>液力偶合器</translation>
    </message>
    <message>
      <source>Coupler filling schedule (all drives); empty = full</source>
      <translation>液力偶合器充液规律（全部驱动）；空 = 全充液</translation>
    </message>
    <message>
      <source>Coupler filling schedule, all drives (no rows: always full)</source>
      <translation>液力偶合器充液规律，全部驱动（无行：始终全充液）</translation>
    </message>
    <message>
      <source>Couplers</source>
      <translation>液力偶合器</translation>
    </message>
    <message>
      <source>Cst</source>
      <translation>CST</translation>
    </message>
    <message>
      <source>Current loop's lag: the torque follows its command with this time constant</source>
      <translation>电流环滞后：转矩以此时间常数跟随其指令</translation>
    </message>
    <message>
      <source>Current loop's time constant</source>
      <translation>电流环时间常数</translation>
    </message>
    <message>
      <source>Customer</source>
      <translation>客户</translation>
    </message>
    <message>
      <source>Cylinder pressure the controller holds (signal pressure)</source>
      <translation>控制器保持的油缸压力（信号 pressure）</translation>
    </message>
    <message>
      <source>Cylinder speed commanded per bar of pressure error</source>
      <translation>每 bar 压力偏差指令的油缸速度</translation>
    </message>
    <message>
      <source>Cylinder speed commanded per kN of tension error</source>
      <translation>每 kN 张力偏差指令的油缸速度</translation>
    </message>
    <message>
      <source>Damping ratio of one control volume's spring–damper</source>
      <translation>单个控制体弹簧–阻尼的阻尼比</translation>
    </message>
    <message>
      <source>Date of this revision (e.g. 2026-12-15)</source>
      <translation>本版本日期（如 2026-12-15）</translation>
    </message>
    <message>
      <source>Description</source>
      <translation>说明</translation>
    </message>
    <message>
      <source>Design studies: parameter sweeps, samples and optimisations over a base scenario</source>
      <translation>设计研究：在基准工况上进行参数扫描、抽样和优化</translation>
    </message>
    <message>
      <source>Differential evolution: population per parameter</source>
      <translation>差分进化：每个参数的种群规模</translation>
    </message>
    <message>
      <source>Direction the shearer cuts in first (it turns at the face ends)</source>
      <translation>采煤机起始割煤方向（在工作面端头折返）</translation>
    </message>
    <message>
      <source>Distance between flights along the chain (twin model)</source>
      <translation>沿链条的刮板间距（双股模型）</translation>
    </message>
    <message>
      <source>Distance between head and tail sprocket centres (follows length − overhangs)</source>
      <translation>机头与机尾链轮中心距（= 输送长度 − 伸出长度）</translation>
    </message>
    <message>
      <source>Drain valve: fill lost per second</source>
      <translation>排液阀：每秒减少的充液率</translation>
    </message>
    <message>
      <source>Drive</source>
      <translation>驱动</translation>
    </message>
    <message>
      <source>Drive type</source>
      <translation>驱动类型</translation>
    </message>
    <message>
      <source>Drive whose motor trips off the supply (its name: head, tail, or head1, head2 … when an end has several)</source>
      <translation>电动机断电跳闸的驱动（其名称：head、tail，一端有多台时为 head1、head2 …）</translation>
    </message>
    <message>
      <source>Drive whose torque or speed this one follows (a follower); empty = speed-controlled master</source>
      <translation>本驱动跟随其转矩或转速的驱动（从机）；空 = 速度控制的主机</translation>
    </message>
    <message>
      <source>Drive whose torque this one shares (closed loop on load share); empty = its own control</source>
      <translation>本驱动分担其转矩的驱动（按负载分配闭环控制）；空 = 自身控制</translation>
    </message>
    <message>
      <source>Drives at the head (main gate)</source>
      <translation>机头（主巷）驱动数</translation>
    </message>
    <message>
      <source>Drives at the tail; 0 = a head-only conveyor (an idler sprocket at the tail)</source>
      <translation>机尾驱动数；0 = 仅机头驱动的输送机（机尾为从动链轮）</translation>
    </message>
    <message>
      <source>Duration</source>
      <translation>持续时间</translation>
    </message>
    <message>
      <source>Duty cycle</source>
      <translation>工作循环</translation>
    </message>
    <message>
      <source>Effective inertia of each shaft, input first (one more than stages)</source>
      <translation>各轴的等效转动惯量，自输入轴起（比级数多一个）</translation>
    </message>
    <message>
      <source>Effective pitch radius r</source>
      <translation>有效节圆半径 r</translation>
    </message>
    <message>
      <source>Element</source>
      <translation>控制体</translation>
    </message>
    <message>
      <source>End</source>
      <translation>所在端</translation>
    </message>
    <message>
      <source>End share</source>
      <translation>本端份额</translation>
    </message>
    <message>
      <source>Engine runs (one scenario each)</source>
      <translation>仿真运行次数（每次一个工况）</translation>
    </message>
    <message>
      <source>Engineer</source>
      <translation>工程师</translation>
    </message>
    <message>
      <source>Equivalent circuit of the dq model; empty = estimated from the nameplate</source>
      <translation>dq 模型的等效电路；留空 = 按铭牌估算</translation>
    </message>
    <message>
      <source>Explicit values (the field's unit)</source>
      <translation>给定取值（该字段的单位）</translation>
    </message>
    <message>
      <source>Exponent κ of the gas law p·V^κ = const (1 isothermal, 1.4 adiabatic)</source>
      <translation>气体状态方程 p·V^κ = 常数 的指数 κ（1 为等温，1.4 为绝热）</translation>
    </message>
    <message>
      <source>Extension of the cylinder when the pretension is set</source>
      <translation>设定预紧力时的油缸伸出量</translation>
    </message>
    <message>
      <source>Extra chain in the loop beyond 2 × centre distance + sprocket wraps (slack at the drives)</source>
      <translation>链环中超出 2 × 中心距 + 链轮包绕长度的附加链长（驱动处的松弛）</translation>
    </message>
    <message>
      <source>Factor</source>
      <translation>系数</translation>
    </message>
    <message>
      <source>Fastest the controller extends or retracts (its pump's rate limit)</source>
      <translation>控制器伸出或缩回的最大速度（其油泵的流量限制）</translation>
    </message>
    <message>
      <source>Feed multiplier during the surge</source>
      <translation>冲击给料期间的给料倍数</translation>
    </message>
    <message>
      <source>Feeding begins</source>
      <translation>开始给料</translation>
    </message>
    <message>
      <source>Field path, e.g. friction.loaded.sliding</source>
      <translation>字段路径，如 friction.loaded.sliding</translation>
    </message>
    <message>
      <source>Field path, e.g. scenario.pretension_kN</source>
      <translation>字段路径，如 scenario.pretension_kN</translation>
    </message>
    <message>
      <source>Fields that follow this parameter</source>
      <translation>随此参数变化的字段</translation>
    </message>
    <message>
      <source>Figure</source>
      <translation>指标</translation>
    </message>
    <message>
      <source>Figures</source>
      <translation>指标</translation>
    </message>
    <message>
      <source>Fill</source>
      <translation>充液率</translation>
    </message>
    <message>
      <source>Fill at the start of a run (0 = empty)</source>
      <translation>运行开始时的充液率（0 = 空）</translation>
    </message>
    <message>
      <source>Fill held after the motor's switch-on</source>
      <translation>电机合闸后保持充液不变的时间</translation>
    </message>
    <message>
      <source>Fill the drain valve leaves (residual)</source>
      <translation>排液阀排空后剩余的充液率</translation>
    </message>
    <message>
      <source>Fill valve: fill gained per second</source>
      <translation>充液阀：每秒增加的充液率</translation>
    </message>
    <message>
      <source>Filling</source>
      <translation>充液</translation>
    </message>
    <message>
      <source>Filling level, 1 = full working fill</source>
      <translation>充液率，1 = 全工作充液</translation>
    </message>
    <message>
      <source>First value of a range</source>
      <translation>范围的起始值</translation>
    </message>
    <message>
      <source>Fits of unknown parameters to published or measured figures, with their last result</source>
      <translation>未知参数对公布或实测指标的拟合，及其最近结果</translation>
    </message>
    <message>
      <source>Fluid coupler of each drive</source>
      <translation>各驱动的液力偶合器</translation>
    </message>
    <message>
      <source>Fluid couplers fitted (else rigid motor–gearbox)</source>
      <translation>装有液力偶合器（否则电动机与减速器刚性连接）</translation>
    </message>
    <message>
      <source>Fluid couplers fitted (off: rigid motor–gearbox)</source>
      <translation>装有液力偶合器（关闭：电动机与减速器刚性连接）</translation>
    </message>
    <message>
      <source>For per-drive figures: mean or max over the drives, or a drive's name (head, tail, head1, head2 …)</source>
      <translation>对逐驱动指标：各驱动的平均值或最大值，或某驱动的名称（head、tail、head1、head2 …）</translation>
    </message>
    <message>
      <source>Force of the obstacle: it brakes the volume to rest, then holds it while the force on it stays within this</source>
      <translation>障碍物的力：以此力将该控制体制动至静止，此后只要作用于其上的力不超过此值即将其卡住</translation>
    </message>
    <message>
      <source>Friction area of one face</source>
      <translation>单个摩擦面的面积</translation>
    </message>
    <message>
      <source>Friction coefficient μ of the wet discs</source>
      <translation>湿式摩擦片的摩擦系数 μ</translation>
    </message>
    <message>
      <source>Friction faces of the disc pack</source>
      <translation>摩擦片组的摩擦面数</translation>
    </message>
    <message>
      <source>Friction μ between chain/bulk and chute in bends</source>
      <translation>弯曲段链条/物料与溜槽间的摩擦系数 μ</translation>
    </message>
    <message>
      <source>From the Jacobian, with the tolerances as σ; empty on a bound (no fitted value)</source>
      <translation>由雅可比矩阵求得，以容差为 σ；处于边界时为空（不是拟合值）</translation>
    </message>
    <message>
      <source>Gearbox</source>
      <translation>减速器</translation>
    </message>
    <message>
      <source>Gearbox efficiency η_G</source>
      <translation>减速器效率 η_G</translation>
    </message>
    <message>
      <source>Gearbox loss law: load (a loss in proportion to the torque carried, plus the no-load share as drag in proportion to speed) or viscous (the paper's (38): the whole rated loss as damping c_eq = (1 − η)·T_N/ω_N)</source>
      <translation>减速器损耗规律：load（与所传递转矩成正比的损耗，加上空载份额作为与转速成正比的阻力）或 viscous（论文式 (38)：全部额定损耗作为阻尼 c_eq = (1 − η)·T_N/ω_N）</translation>
    </message>
    <message>
      <source>Gearbox of each drive</source>
      <translation>各驱动的减速器</translation>
    </message>
    <message>
      <source>Generations or iterations at most</source>
      <translation>最大代数或迭代次数</translation>
    </message>
    <message>
      <source>Grid points over lower … upper</source>
      <translation>下限 … 上限之间的网格点数</translation>
    </message>
    <message>
      <source>Half width of the band round the set point where it does nothing</source>
      <translation>设定点附近不动作区间的半宽</translation>
    </message>
    <message>
      <source>Half width of the pressure deadband</source>
      <translation>压力死区的半宽</translation>
    </message>
    <message>
      <source>Haulage m</source>
      <translation>牵引速度</translation>
    </message>
    <message>
      <source>Head overhang: conveying length beyond the head sprocket centre</source>
      <translation>机头伸出长度：超出机头链轮中心的输送长度</translation>
    </message>
    <message>
      <source>Headline figures, units in the keys</source>
      <translation>关键指标，单位见键名</translation>
    </message>
    <message>
      <source>Height of the bulk on the pans</source>
      <translation>中部槽上物料高度</translation>
    </message>
    <message>
      <source>Highest acceptable steady chain speed</source>
      <translation>允许的最高稳态链速</translation>
    </message>
    <message>
      <source>Highest clutch pressure</source>
      <translation>离合器最高压力</translation>
    </message>
    <message>
      <source>Highest rated power at the reference speed</source>
      <translation>参考转速下的最大额定功率</translation>
    </message>
    <message>
      <source>Highest steady motor power as a share of rated</source>
      <translation>稳态电动机功率占额定功率的最高比例</translation>
    </message>
    <message>
      <source>Highest value of a sample or an optimisation</source>
      <translation>抽样或优化的最大值</translation>
    </message>
    <message>
      <source>Highest value the fit may try (the field's unit)</source>
      <translation>拟合可尝试的最大值（该字段的单位）</translation>
    </message>
    <message>
      <source>Hours the pattern repeats for (0 = the given repeats)</source>
      <translation>作业模式重复的小时数（0 = 按给定次数）</translation>
    </message>
    <message>
      <source>How the run ended</source>
      <translation>运行的结束方式</translation>
    </message>
    <message>
      <source>Hydraulic lag: the pressure follows its command with this time constant</source>
      <translation>液压滞后：压力以此时间常数跟随其指令</translation>
    </message>
    <message>
      <source>Hydraulic tail tensioner (None: a fixed tail, the loop length set once)</source>
      <translation>机尾液压张紧装置（无：机尾固定，链环长度一次设定）</translation>
    </message>
    <message>
      <source>ISO 8601 time, UTC</source>
      <translation>ISO 8601 时间，UTC</translation>
    </message>
    <message>
      <source>Impeller-shaft inertia J_Fin</source>
      <translation>泵轮轴转动惯量 J_Fin</translation>
    </message>
    <message>
      <source>Independent targets less parameters: at 0 or below the fit proves nothing beyond reproducing its targets</source>
      <translation>独立目标数减去参数数：为 0 或更小时，拟合除复现其目标外不能证明任何东西</translation>
    </message>
    <message>
      <source>Initial</source>
      <translation>初值</translation>
    </message>
    <message>
      <source>Input speed the power range applies at (power ∝ speed³)</source>
      <translation>功率范围对应的输入转速（功率 ∝ 转速³）</translation>
    </message>
    <message>
      <source>Inputs sha256</source>
      <translation>输入 sha256</translation>
    </message>
    <message>
      <source>Installed / demanded power per drive</source>
      <translation>每驱动装机功率 / 需用功率</translation>
    </message>
    <message>
      <source>Installed power, all drives</source>
      <translation>装机功率，全部驱动</translation>
    </message>
    <message>
      <source>Interval of the stored time series</source>
      <translation>存储时间序列的间隔</translation>
    </message>
    <message>
      <source>Its time series are in the sidecar file next to the project</source>
      <translation>其时间序列在项目旁的附属文件中</translation>
    </message>
    <message>
      <source>Jam</source>
      <translation>卡链</translation>
    </message>
    <message>
      <source>Karnopp zero-velocity band DV</source>
      <translation>Karnopp 零速带宽 DV</translation>
    </message>
    <message>
      <source>Key path in the run summary</source>
      <translation>运行摘要中的键路径</translation>
    </message>
    <message>
      <source>Kind</source>
      <translation>类型</translation>
    </message>
    <message>
      <source>Label of the target in reports</source>
      <translation>报告中该目标的标签</translation>
    </message>
    <message>
      <source>Lag of the circulating flow in the torus (its fluid's inertia); 0 = the static curve at every instant</source>
      <translation>工作腔内循环流量的滞后（液体惯性）；0 = 每一时刻均按静态特性曲线</translation>
    </message>
    <message>
      <source>Largest allowed value</source>
      <translation>允许的最大值</translation>
    </message>
    <message>
      <source>Last result</source>
      <translation>最近结果</translation>
    </message>
    <message>
      <source>Last value of a range (included when on a step)</source>
      <translation>范围的终止值（落在步长上时包含在内）</translation>
    </message>
    <message>
      <source>Length beyond the nominal loop (a replaced section, a mismatched pair)</source>
      <translation>超出名义链环的长度（更换过的链段、不匹配的链对）</translation>
    </message>
    <message>
      <source>Length l of one line pan</source>
      <translation>单节中部槽长度 l</translation>
    </message>
    <message>
      <source>Length of the closed chain loop (follows 2 × centres + wraps + extra)</source>
      <translation>闭合链环长度（= 2 × 中心距 + 包绕 + 附加链长）</translation>
    </message>
    <message>
      <source>Length of the dip</source>
      <translation>电压跌落持续时间</translation>
    </message>
    <message>
      <source>Length of the segment; 0 = a cut until the shearer reaches the face end (its distance over the haulage speed)</source>
      <translation>该段时长；0 = 割煤直至采煤机到达工作面端头（其距离除以牵引速度）</translation>
    </message>
    <message>
      <source>Length of the surge</source>
      <translation>冲击给料持续时间</translation>
    </message>
    <message>
      <source>Length offset</source>
      <translation>长度偏差</translation>
    </message>
    <message>
      <source>Limitation threshold: drain above it</source>
      <translation>限矩阈值：超过即排液</translation>
    </message>
    <message>
      <source>Link pitch p</source>
      <translation>链环节距 p</translation>
    </message>
    <message>
      <source>Load</source>
      <translation>负载</translation>
    </message>
    <message>
      <source>Loading</source>
      <translation>装载</translation>
    </message>
    <message>
      <source>Loading coefficient ψ of the chute cross-section</source>
      <translation>中部槽断面装满系数 ψ</translation>
    </message>
    <message>
      <source>Loading model</source>
      <translation>装载模型</translation>
    </message>
    <message>
      <source>Local time the run started (ISO 8601)</source>
      <translation>运行开始的本地时间（ISO 8601）</translation>
    </message>
    <message>
      <source>Longest acceptable time until the chain speed settles</source>
      <translation>链速达到稳定的最长允许时间</translation>
    </message>
    <message>
      <source>Loose bulk density of the coal</source>
      <translation>煤的松散密度</translation>
    </message>
    <message>
      <source>Lower</source>
      <translation>下限</translation>
    </message>
    <message>
      <source>Lowest acceptable safety factor, breaking force over maximum dynamic tension</source>
      <translation>最低允许安全系数（破断载荷 / 最大动张力）</translation>
    </message>
    <message>
      <source>Lowest acceptable safety factor, breaking force over maximum static tension (stage 1)</source>
      <translation>最低可接受安全系数：破断力 / 最大静张力（第 1 阶段）</translation>
    </message>
    <message>
      <source>Lowest acceptable steady chain speed</source>
      <translation>最低允许稳态链速</translation>
    </message>
    <message>
      <source>Lowest rated power at the reference speed</source>
      <translation>参考转速下的最小额定功率</translation>
    </message>
    <message>
      <source>Lowest value of a sample or an optimisation</source>
      <translation>抽样或优化的最小值</translation>
    </message>
    <message>
      <source>Lowest value the fit may try (the field's unit)</source>
      <translation>拟合可尝试的最小值（该字段的单位）</translation>
    </message>
    <message>
      <source>Magnetizing reactance X_m</source>
      <translation>励磁电抗 X_m</translation>
    </message>
    <message>
      <source>Mass of the sliding tail frame with its sprocket (and drive)</source>
      <translation>可滑动机尾架连同链轮（及驱动）的质量</translation>
    </message>
    <message>
      <source>Maximum angle α′ between adjacent pans</source>
      <translation>相邻中部槽最大夹角 α′</translation>
    </message>
    <message>
      <source>Mean friction radius of the discs</source>
      <translation>摩擦片的平均摩擦半径</translation>
    </message>
    <message>
      <source>Mean inclination of the face; &gt; 0 climbs toward the head</source>
      <translation>工作面平均倾角；&gt; 0 表示向机头上行</translation>
    </message>
    <message>
      <source>Minimum breaking force of all strands together</source>
      <translation>全部链股的最小破断载荷</translation>
    </message>
    <message>
      <source>Minimum tensile (breaking) stress σ: F_min = 2·(πd²/4)·σ per strand</source>
      <translation>最小抗拉（破断）应力 σ：每股 F_min = 2·(πd²/4)·σ</translation>
    </message>
    <message>
      <source>Mode of the tail tensioner in this scenario (project: the tensioner's own mode)</source>
      <translation>本工况中机尾张紧装置的模式（project：张紧装置自身的模式）</translation>
    </message>
    <message>
      <source>Model</source>
      <translation>模型值</translation>
    </message>
    <message>
      <source>Motor</source>
      <translation>电动机</translation>
    </message>
    <message>
      <source>Motor model: 'simplified' (catalog torque curve) or 'dq' (two-axis electrical)</source>
      <translation>电动机模型：'simplified'（产品样本转矩曲线）或 'dq'（两相轴系电气模型）</translation>
    </message>
    <message>
      <source>Motor of each drive</source>
      <translation>各驱动的电动机</translation>
    </message>
    <message>
      <source>Motor speed set, share of its rated speed</source>
      <translation>电动机转速设定值，占其额定转速的比例</translation>
    </message>
    <message>
      <source>Motor speed, share of synchronous, before filling starts (0 = none)</source>
      <translation>开始充液前电机须达到的转速（占同步转速的百分比，0 = 不限）</translation>
    </message>
    <message>
      <source>Motor switch-on time of each drive</source>
      <translation>各驱动电动机合闸时间</translation>
    </message>
    <message>
      <source>Motor switch-on time of each drive (in the order of the drives)</source>
      <translation>各驱动电动机合闸时间（按驱动顺序）</translation>
    </message>
    <message>
      <source>Motor trips (a motor cut from the supply)</source>
      <translation>电动机跳闸（电动机断电）</translation>
    </message>
    <message>
      <source>Name</source>
      <translation>名称</translation>
    </message>
    <message>
      <source>Name of the base scenario</source>
      <translation>基准工况的名称</translation>
    </message>
    <message>
      <source>Normalized</source>
      <translation>归一化</translation>
    </message>
    <message>
      <source>Number of chain strands</source>
      <translation>链条股数</translation>
    </message>
    <message>
      <source>Number of full undulation waves along the face</source>
      <translation>沿工作面起伏的完整波数</translation>
    </message>
    <message>
      <source>Number of pole pairs</source>
      <translation>极对数</translation>
    </message>
    <message>
      <source>Number of teeth (pockets)</source>
      <translation>齿数（窝数）</translation>
    </message>
    <message>
      <source>Oil in hoses and cylinder ends beside the swept volume (automatic mode)</source>
      <translation>工作容积以外软管和油缸端部中的油液（自动模式）</translation>
    </message>
    <message>
      <source>On a bound: the value the targets want beyond it (a linear step from the bound, the others held), so where the bound would have to move: a model mismatch</source>
      <translation>处于边界时：目标要求的越出边界的值（自边界的线性步长，其余参数不变），即边界需移动到的位置：模型失配</translation>
    </message>
    <message>
      <source>On bound</source>
      <translation>位于边界</translation>
    </message>
    <message>
      <source>Opening pressure of the relief valve on the cylinder</source>
      <translation>油缸安全阀的开启压力</translation>
    </message>
    <message>
      <source>Optimisation</source>
      <translation>优化</translation>
    </message>
    <message>
      <source>Output interval</source>
      <translation>输出间隔</translation>
    </message>
    <message>
      <source>Output interval of the stored time series</source>
      <translation>存储时间序列的输出间隔</translation>
    </message>
    <message>
      <source>Overall drive efficiency η</source>
      <translation>传动总效率 η</translation>
    </message>
    <message>
      <source>Overload: torque limit, share of the motor's rated torque</source>
      <translation>过载：转矩限值，占电动机额定转矩的比例</translation>
    </message>
    <message>
      <source>Parameters</source>
      <translation>参数</translation>
    </message>
    <message>
      <source>Path</source>
      <translation>路径</translation>
    </message>
    <message>
      <source>Path of the field that follows</source>
      <translation>跟随字段的路径</translation>
    </message>
    <message>
      <source>Piston area of the cylinders together (two of 160 mm bore: 402 cm²)</source>
      <translation>全部油缸的活塞总面积（两个 160 mm 缸径：402 cm²）</translation>
    </message>
    <message>
      <source>Place of the jam: distance from the head sprocket along the face</source>
      <translation>卡链位置：沿工作面距机头链轮的距离</translation>
    </message>
    <message>
      <source>Plausible</source>
      <translation>合理范围</translation>
    </message>
    <message>
      <source>Points of a sample (lhs, sobol; base N of saltelli)</source>
      <translation>抽样点数（lhs、sobol；saltelli 为基数 N）</translation>
    </message>
    <message>
      <source>Points the window is resampled to</source>
      <translation>时间窗重采样的点数</translation>
    </message>
    <message>
      <source>Power ratio K = P_head / P_tail</source>
      <translation>功率比 K = P_机头 / P_机尾</translation>
    </message>
    <message>
      <source>Pressure ramp to full, or the chain speed reference's ramp</source>
      <translation>压力升至满压的斜坡时间，或链速参考的斜坡时间</translation>
    </message>
    <message>
      <source>Pretension</source>
      <translation>预紧力</translation>
    </message>
    <message>
      <source>Project metadata for the report</source>
      <translation>报告用的项目信息</translation>
    </message>
    <message>
      <source>Random seed of a sample</source>
      <translation>抽样的随机种子</translation>
    </message>
    <message>
      <source>Random seed of differential evolution</source>
      <translation>差分进化的随机种子</translation>
    </message>
    <message>
      <source>Range of physically plausible values; the bounds must lie inside it</source>
      <translation>物理上合理的取值范围；上下限须位于其内</translation>
    </message>
    <message>
      <source>Rated capacity</source>
      <translation>额定运量</translation>
    </message>
    <message>
      <source>Rated efficiency</source>
      <translation>额定效率</translation>
    </message>
    <message>
      <source>Rated line voltage</source>
      <translation>额定线电压</translation>
    </message>
    <message>
      <source>Rated output current</source>
      <translation>额定输出电流</translation>
    </message>
    <message>
      <source>Rated output torque</source>
      <translation>额定输出转矩</translation>
    </message>
    <message>
      <source>Rated power factor</source>
      <translation>额定功率因数</translation>
    </message>
    <message>
      <source>Rated shaft power</source>
      <translation>额定轴功率</translation>
    </message>
    <message>
      <source>Rated speed</source>
      <translation>额定转速</translation>
    </message>
    <message>
      <source>Rated torque</source>
      <translation>额定转矩</translation>
    </message>
    <message>
      <source>Ratio of each stage, input to output</source>
      <translation>各级传动比，自输入至输出</translation>
    </message>
    <message>
      <source>Ratio of the tied field to the parameter</source>
      <translation>关联字段与该参数之比</translation>
    </message>
    <message>
      <source>Reason</source>
      <translation>依据</translation>
    </message>
    <message>
      <source>Refill below the threshold less this (same unit as the threshold)</source>
      <translation>低于阈值减去此值时重新充液（单位同阈值）</translation>
    </message>
    <message>
      <source>Repeats</source>
      <translation>重复</translation>
    </message>
    <message>
      <source>Required capacity: the design's (stage 1) and a run's steady capacity (stage 3)</source>
      <translation>要求运量：设计运量（第 1 阶段）与仿真稳态运量（第 3 阶段）</translation>
    </message>
    <message>
      <source>Residual</source>
      <translation>残差</translation>
    </message>
    <message>
      <source>Resistance coefficient μ0 of the loaded run</source>
      <translation>重载段阻力系数 μ0</translation>
    </message>
    <message>
      <source>Resistance coefficient μx of the return run</source>
      <translation>回空段阻力系数 μx</translation>
    </message>
    <message>
      <source>Revision of the design</source>
      <translation>设计版本</translation>
    </message>
    <message>
      <source>Rotor inertia</source>
      <translation>转子转动惯量</translation>
    </message>
    <message>
      <source>Rotor leakage reactance X_σr′</source>
      <translation>转子漏抗 X_σr′</translation>
    </message>
    <message>
      <source>Rotor resistance R_r′</source>
      <translation>转子电阻 R_r′</translation>
    </message>
    <message>
      <source>Rotor resistance at standstill / at zero slip (deep-bar skin effect, linear in slip)</source>
      <translation>堵转时与零转差时的转子电阻之比（深槽集肤效应，随转差率线性变化）</translation>
    </message>
    <message>
      <source>Rotor resistance per phase</source>
      <translation>每相转子电阻</translation>
    </message>
    <message>
      <source>Round the ramp's ends (S-curve: no jerk at start and end)</source>
      <translation>斜坡两端圆滑过渡（S 曲线：起止无冲击）</translation>
    </message>
    <message>
      <source>Round-link wire diameter d</source>
      <translation>圆环链棒料直径 d</translation>
    </message>
    <message>
      <source>Run of the chain that jams: the upper (loaded) run or the return run</source>
      <translation>卡链的链段：上链（重载段）或回空段</translation>
    </message>
    <message>
      <source>Run summary (afc_studio.evaluate.summary.summarize), units in the key names</source>
      <translation>运行摘要（afc_studio.evaluate.summary.summarize），单位在键名中</translation>
    </message>
    <message>
      <source>Runs kept for comparison in stage 3: scenario name → its run summary (afc_studio.evaluate.summary.summarize, units in the key names)</source>
      <translation>阶段 3 中保存用于对比的运行：工况名称 → 运行摘要（afc_studio.evaluate.summary.summarize，单位见键名）</translation>
    </message>
    <message>
      <source>Runs saved with the project, the last one run last</source>
      <translation>随项目保存的运行，最后一次运行排在最后</translation>
    </message>
    <message>
      <source>S-N curve: cycles to failure at the reference stress range</source>
      <translation>S-N 曲线：参考应力幅下的失效循环次数</translation>
    </message>
    <message>
      <source>S-N curve: exponent m of N ∝ Δσ^−m</source>
      <translation>S-N 曲线：N ∝ Δσ^−m 的指数 m</translation>
    </message>
    <message>
      <source>S-N curve: stress range that the chain survives fatigue_reference_cycles times</source>
      <translation>S-N 曲线：链条可承受 fatigue_reference_cycles 次的应力幅</translation>
    </message>
    <message>
      <source>S-N curve: stress ranges below this cause no damage</source>
      <translation>S-N 曲线：低于此应力幅不产生损伤</translation>
    </message>
    <message>
      <source>SHA-256 of the project inputs and the scenario the run simulated</source>
      <translation>项目输入及所仿真工况的 SHA-256</translation>
    </message>
    <message>
      <source>Samples</source>
      <translation>样本数</translation>
    </message>
    <message>
      <source>Sampling</source>
      <translation>抽样</translation>
    </message>
    <message>
      <source>Scenario</source>
      <translation>工况</translation>
    </message>
    <message>
      <source>Scenario the run belongs to (follows a rename)</source>
      <translation>运行所属的工况（随重命名更新）</translation>
    </message>
    <message>
      <source>Scenario whose run gives the model's value</source>
      <translation>提供模型值的运行所属工况</translation>
    </message>
    <message>
      <source>Seed</source>
      <translation>随机种子</translation>
    </message>
    <message>
      <source>Sensitivity</source>
      <translation>敏感性</translation>
    </message>
    <message>
      <source>Series</source>
      <translation>时间序列</translation>
    </message>
    <message>
      <source>Share of each figure's variance per parameter</source>
      <translation>各参数对每个指标方差的贡献份额</translation>
    </message>
    <message>
      <source>Share of its end's power (all drives at an end give one, summing to 1; none = equal shares)</source>
      <translation>在本端功率中的份额（一端的所有驱动都给出，合计为 1；都不给 = 平均分担）</translation>
    </message>
    <message>
      <source>Share of the chain's axial stiffness EA this strand has</source>
      <translation>该链股所占链条轴向刚度 EA 的份额</translation>
    </message>
    <message>
      <source>Share of the gearbox's rated loss that does not depend on the load (the load law)</source>
      <translation>减速器额定损耗中与负载无关的份额（load 规律）</translation>
    </message>
    <message>
      <source>Shearer's distance from the head at the start</source>
      <translation>初始时采煤机距机头的距离</translation>
    </message>
    <message>
      <source>Shearer's haulage speed along the face</source>
      <translation>采煤机沿工作面的牵引速度</translation>
    </message>
    <message>
      <source>Shearer's haulage speed while it cuts</source>
      <translation>采煤机割煤时的牵引速度</translation>
    </message>
    <message>
      <source>Shortest acceptable chain fatigue life when the scenario's duty repeats</source>
      <translation>工况重复运行时链条的最短允许疲劳寿命</translation>
    </message>
    <message>
      <source>Signal</source>
      <translation>信号</translation>
    </message>
    <message>
      <source>Signal name of the simulation result</source>
      <translation>仿真结果的信号名</translation>
    </message>
    <message>
      <source>Simulated time</source>
      <translation>仿真时长</translation>
    </message>
    <message>
      <source>Simulated time (at least one output_interval_s)</source>
      <translation>仿真时长（至少一个输出间隔）</translation>
    </message>
    <message>
      <source>Site (mine, face)</source>
      <translation>现场（矿井、工作面）</translation>
    </message>
    <message>
      <source>Slack tension the controller holds (signal slack_tension)</source>
      <translation>控制器保持的松边张力（信号 slack_tension）</translation>
    </message>
    <message>
      <source>Sliding friction coefficient μ_c</source>
      <translation>滑动摩擦系数 μ_c</translation>
    </message>
    <message>
      <source>Sliding friction of the frame on its base</source>
      <translation>机尾架在底座上的滑动摩擦</translation>
    </message>
    <message>
      <source>Smallest allowed value</source>
      <translation>允许的最小值</translation>
    </message>
    <message>
      <source>Speed controller's gain: rated torques per rated speed of error</source>
      <translation>速度控制器增益：每单位额定转速偏差对应的额定转矩倍数</translation>
    </message>
    <message>
      <source>Speed controller's integral time</source>
      <translation>速度控制器积分时间</translation>
    </message>
    <message>
      <source>Speed ramp from standstill to the speed set</source>
      <translation>自静止升至转速设定值的斜坡时间</translation>
    </message>
    <message>
      <source>Speed ratios i = turbine/impeller of the λ table, rising from 0 to 1</source>
      <translation>λ 表的转速比 i = 涡轮/泵轮，由 0 增至 1</translation>
    </message>
    <message>
      <source>Speed set's fall at rated torque in speed control (give a droop follower and its master the same: they share alike)</source>
      <translation>速度控制中额定转矩下速度设定值的下降量（下垂从机与其主机取相同值时负载均分）</translation>
    </message>
    <message>
      <source>Sprocket</source>
      <translation>链轮</translation>
    </message>
    <message>
      <source>Sprocket and shaft inertia</source>
      <translation>链轮及轴的转动惯量</translation>
    </message>
    <message>
      <source>Sprocket of the drives</source>
      <translation>驱动链轮</translation>
    </message>
    <message>
      <source>Sprocket shaft the drive turns: head (main gate) or tail</source>
      <translation>驱动所带的链轮轴：机头（主巷）或机尾</translation>
    </message>
    <message>
      <source>Standard, catalogue or note on where values come from</source>
      <translation>数值来源的标准、样本或说明</translation>
    </message>
    <message>
      <source>Start</source>
      <translation>起始值</translation>
    </message>
    <message>
      <source>Start delay</source>
      <translation>起动延时</translation>
    </message>
    <message>
      <source>Start of the dip</source>
      <translation>电压跌落开始时刻</translation>
    </message>
    <message>
      <source>Start of the surge</source>
      <translation>冲击给料开始时刻</translation>
    </message>
    <message>
      <source>Start value; empty = the project's value (1 for a coupler factor)</source>
      <translation>初值；空 = 项目中的值（偶合器系数为 1）</translation>
    </message>
    <message>
      <source>Started</source>
      <translation>开始时间</translation>
    </message>
    <message>
      <source>Static friction coefficient μ_s</source>
      <translation>静摩擦系数 μ_s</translation>
    </message>
    <message>
      <source>Static friction of the frame on its base</source>
      <translation>机尾架在底座上的静摩擦</translation>
    </message>
    <message>
      <source>Stator leakage reactance X_σs</source>
      <translation>定子漏抗 X_σs</translation>
    </message>
    <message>
      <source>Stator resistance R_s</source>
      <translation>定子电阻 R_s</translation>
    </message>
    <message>
      <source>Status</source>
      <translation>状态</translation>
    </message>
    <message>
      <source>Std error</source>
      <translation>标准误差</translation>
    </message>
    <message>
      <source>Steel grade (B, C, D)</source>
      <translation>钢级（B、C、D）</translation>
    </message>
    <message>
      <source>Steel grade (B, C, D) as the chains name it</source>
      <translation>链条所标的钢级（B、C、D）</translation>
    </message>
    <message>
      <source>Step</source>
      <translation>步长</translation>
    </message>
    <message>
      <source>Step of a range</source>
      <translation>范围的步长</translation>
    </message>
    <message>
      <source>Stiffness of one flight against the two strands' relative displacement (twin model)</source>
      <translation>单块刮板抵抗两链股相对位移的刚度（双股模型）</translation>
    </message>
    <message>
      <source>Stiffness of the end stops at either end of the stroke</source>
      <translation>行程两端限位挡块的刚度</translation>
    </message>
    <message>
      <source>Stiffness share</source>
      <translation>刚度份额</translation>
    </message>
    <message>
      <source>Stop</source>
      <translation>终止值</translation>
    </message>
    <message>
      <source>Strands in the pan: single-centre (1), twin outboard (2), double-centre (2); empty for other strand counts</source>
      <translation>中部槽内的链条布置：中单链（1）、边双链（2）、中双链（2）；其他股数为空</translation>
    </message>
    <message>
      <source>Stroke of the cylinder</source>
      <translation>油缸行程</translation>
    </message>
    <message>
      <source>Summary</source>
      <translation>摘要</translation>
    </message>
    <message>
      <source>Supply dip seen by dq motors</source>
      <translation>dq 电动机所受的电网电压跌落</translation>
    </message>
    <message>
      <source>Supply frequency</source>
      <translation>电源频率</translation>
    </message>
    <message>
      <source>Supply voltage during the dip, share of rated</source>
      <translation>跌落期间电源电压占额定值的比例</translation>
    </message>
    <message>
      <source>Tail overhang: conveying length beyond the tail sprocket centre</source>
      <translation>机尾伸出长度：超出机尾链轮中心的输送长度</translation>
    </message>
    <message>
      <source>Tail sprocket of a conveyor without tail drive (an idler); required then, unused otherwise</source>
      <translation>无机尾驱动时的机尾链轮（从动轮）；此时必需，否则不用</translation>
    </message>
    <message>
      <source>Target</source>
      <translation>目标值</translation>
    </message>
    <message>
      <source>Target value (empty for a series: RMS of residuals)</source>
      <translation>目标值（时间序列为空：残差均方根）</translation>
    </message>
    <message>
      <source>Target value, in the figure's unit</source>
      <translation>目标值，单位同该指标</translation>
    </message>
    <message>
      <source>Target value, in the signal's unit</source>
      <translation>目标值，单位同该信号</translation>
    </message>
    <message>
      <source>Targets</source>
      <translation>目标</translation>
    </message>
    <message>
      <source>Targets that are independent figures (merged ones counted once, refused ones not)</source>
      <translation>作为独立数据的目标（合并的只计一次，拒绝的不计）</translation>
    </message>
    <message>
      <source>Tensioner mode</source>
      <translation>张紧模式</translation>
    </message>
    <message>
      <source>The GUI's three stages (design, simulation, evaluation) when the file was saved; None in files from before they were kept</source>
      <translation>保存文件时图形界面三个阶段（设计、仿真、评价）的状态；早于此功能的文件中为 None</translation>
    </message>
    <message>
      <source>The controller holds once a jam is caught (signalled by the face's control), for the rest of the run</source>
      <translation>一旦检测到卡链（由工作面控制系统发出信号），控制器在剩余运行中保持不动</translation>
    </message>
    <message>
      <source>The drives: those at the head first, then those at the tail</source>
      <translation>驱动：先机头各驱动，后机尾各驱动</translation>
    </message>
    <message>
      <source>The minimum tension must stay above this (≤ 0 is slack chain)</source>
      <translation>最小张力须高于此值（≤ 0 即为松链）</translation>
    </message>
    <message>
      <source>The model's value at the fitted parameters</source>
      <translation>拟合参数下的模型值</translation>
    </message>
    <message>
      <source>The motor runs up unloaded; the clutch starts to close this long after switch-on</source>
      <translation>电动机空载起动；合闸后经过此时间离合器开始闭合</translation>
    </message>
    <message>
      <source>The pattern: cuts toward the head or tail and idle times, in order</source>
      <translation>作业模式：依次为向机头或机尾割煤及停机时间</translation>
    </message>
    <message>
      <source>The project file text</source>
      <translation>项目文件文本</translation>
    </message>
    <message>
      <source>The target whose information it repeats</source>
      <translation>其信息被重复的目标</translation>
    </message>
    <message>
      <source>The target's name</source>
      <translation>目标名称</translation>
    </message>
    <message>
      <source>The targets refused or merged, and why</source>
      <translation>被拒绝或合并的目标及原因</translation>
    </message>
    <message>
      <source>The two strands a and b of the twin model (used when strand_model is twin)</source>
      <translation>双股模型的两根链股 a 和 b（strand_model 为 twin 时使用）</translation>
    </message>
    <message>
      <source>Tied</source>
      <translation>关联字段</translation>
    </message>
    <message>
      <source>Time</source>
      <translation>时间</translation>
    </message>
    <message>
      <source>Time above the threshold before draining</source>
      <translation>超过阈值多久后开始排液</translation>
    </message>
    <message>
      <source>Time below threshold − hysteresis before refilling</source>
      <translation>低于（阈值 − 回差）多久后重新充液</translation>
    </message>
    <message>
      <source>Time from catching the jam until the controller holds</source>
      <translation>自检测到卡链至控制器保持的时间</translation>
    </message>
    <message>
      <source>Time of the trip</source>
      <translation>跳闸时刻</translation>
    </message>
    <message>
      <source>Time of this filling level</source>
      <translation>该充液率的时刻</translation>
    </message>
    <message>
      <source>Time the obstacle catches the chain</source>
      <translation>障碍物卡住链条的时刻</translation>
    </message>
    <message>
      <source>Times of extra feed</source>
      <translation>额外给料时段</translation>
    </message>
    <message>
      <source>Times the pattern runs (0 = for the given hours)</source>
      <translation>作业模式运行次数（0 = 按给定小时数）</translation>
    </message>
    <message>
      <source>Tolerance</source>
      <translation>容差</translation>
    </message>
    <message>
      <source>Tolerance on the parameter (boundary, bounded scalar; its unit) or relative on the objective (differential evolution)</source>
      <translation>参数的容差（boundary、bounded scalar；参数的单位）或目标函数的相对容差（差分进化）</translation>
    </message>
    <message>
      <source>Torque coefficient λ(i), falling to 0 at i = 1</source>
      <translation>力矩系数 λ(i)，在 i = 1 时降为 0</translation>
    </message>
    <message>
      <source>Trips</source>
      <translation>跳闸</translation>
    </message>
    <message>
      <source>Turbine-shaft inertia J_Fout</source>
      <translation>涡轮轴转动惯量 J_Fout</translation>
    </message>
    <message>
      <source>Two-speed motor: pole pairs of the low-speed winding (empty = single speed)</source>
      <translation>双速电动机：低速绕组的极对数（空 = 单速）</translation>
    </message>
    <message>
      <source>Two-speed motor: rated power on the low-speed winding</source>
      <translation>双速电动机：低速绕组的额定功率</translation>
    </message>
    <message>
      <source>Two-speed motor: rated speed on the low-speed winding</source>
      <translation>双速电动机：低速绕组的额定转速</translation>
    </message>
    <message>
      <source>Uniform feed along the face, or the shearer's cutting rate</source>
      <translation>沿工作面均匀给料，或采煤机割煤产量</translation>
    </message>
    <message>
      <source>Unique scenario name</source>
      <translation>唯一的工况名称</translation>
    </message>
    <message>
      <source>Unique study name</source>
      <translation>唯一的研究名称</translation>
    </message>
    <message>
      <source>Unit</source>
      <translation>单位</translation>
    </message>
    <message>
      <source>Unit of the measured column (kW, kN, r/min, …)</source>
      <translation>实测列的单位（kW、kN、r/min、…）</translation>
    </message>
    <message>
      <source>Unit of value and tolerance (for reports)</source>
      <translation>目标值和容差的单位（用于报告）</translation>
    </message>
    <message>
      <source>Upper</source>
      <translation>上限</translation>
    </message>
    <message>
      <source>Usable chute cross-section for the bulk</source>
      <translation>中部槽可用装载断面</translation>
    </message>
    <message>
      <source>Value</source>
      <translation>数值</translation>
    </message>
    <message>
      <source>Values</source>
      <translation>取值</translation>
    </message>
    <message>
      <source>Valves and controller of a fill-controlled (valve-regulated) coupler; none = constant fill (the scenario's filling schedule only)</source>
      <translation>调速型（阀控充液）耦合器的阀门与控制器；无 = 限矩型恒充液（仅按工况的充液时间表）</translation>
    </message>
    <message>
      <source>Version of this file format</source>
      <translation>文件格式版本</translation>
    </message>
    <message>
      <source>Vfd</source>
      <translation>变频器</translation>
    </message>
    <message>
      <source>Viscous friction per tonne of volume mass</source>
      <translation>每吨控制体质量的黏性摩擦</translation>
    </message>
    <message>
      <source>Voltage dip</source>
      <translation>电压跌落</translation>
    </message>
    <message>
      <source>Wanted</source>
      <translation>所需值</translation>
    </message>
    <message>
      <source>Wear elongation</source>
      <translation>磨损伸长</translation>
    </message>
    <message>
      <source>Wear elongation of the strand</source>
      <translation>该链股的磨损伸长</translation>
    </message>
    <message>
      <source>What the automatic controller measures: the lower of the two tensions at the tail sprocket, or the cylinder pressure</source>
      <translation>自动控制器的测量量：机尾链轮处两侧张力中的较小者，或油缸压力</translation>
    </message>
    <message>
      <source>What the limitation measures: the coupler's transmitted torque (share of the motor's rated torque), its slip, or none (no limitation)</source>
      <translation>限矩控制的测量量：耦合器传递的转矩（占电机额定转矩的百分比）、转差率，或无（不限矩）</translation>
    </message>
    <message>
      <source>What the shearer does: cut toward the head, toward the tail, or idle</source>
      <translation>采煤机的动作：向机头割煤、向机尾割煤或停机等待</translation>
    </message>
    <message>
      <source>When the fit finished, ISO 8601 UTC</source>
      <translation>拟合完成时间，ISO 8601 UTC</translation>
    </message>
    <message>
      <source>Where the sliding friction comes from: 'own' (these values), 'design' (stage 1's coefficients μ0 and μx) or 'calibration' (the project's fitted values, else μ0 and μx); static keeps its ratio to sliding</source>
      <translation>滑动摩擦的来源：'own'（此处数值）、'design'（第 1 阶段的系数 μ0 与 μx）或 'calibration'（项目标定的拟合值，否则为 μ0 与 μx）；静摩擦保持与滑动摩擦之比</translation>
    </message>
    <message>
      <source>Why the model ties it to the other (or to nothing)</source>
      <translation>模型为何将其与另一目标关联（或与任何参数无关）</translation>
    </message>
    <message>
      <source>Why the value is unknown and where the range comes from</source>
      <translation>该值未知的原因及范围的来源</translation>
    </message>
    <message>
      <source>Window end, s; empty = the end of the run</source>
      <translation>时间窗终点，s；空 = 运行结束</translation>
    </message>
    <message>
      <source>Window end, s; empty = the last common time</source>
      <translation>时间窗终点，s；空 = 最后的公共时刻</translation>
    </message>
    <message>
      <source>Window start, s</source>
      <translation>时间窗起点，s</translation>
    </message>
    <message>
      <source>Working fluid density ρ_F</source>
      <translation>工作液密度 ρ_F</translation>
    </message>
    <message>
      <source>automatic (controller)</source>
      <translation>automatic（自动控制）</translation>
    </message>
    <message>
      <source>calibration (the fitted values)</source>
      <translation>calibration（拟合值）</translation>
    </message>
    <message>
      <source>constant load</source>
      <translation>恒定负载</translation>
    </message>
    <message>
      <source>cst (controlled-start transmission)</source>
      <translation>cst（可控启动传动）</translation>
    </message>
    <message>
      <source>cut_to_head (cutting toward the head)</source>
      <translation>cut_to_head（向机头方向割煤）</translation>
    </message>
    <message>
      <source>cut_to_tail (cutting toward the tail)</source>
      <translation>cut_to_tail（向机尾方向割煤）</translation>
    </message>
    <message>
      <source>design (stage 1's coefficients)</source>
      <translation>design（第 1 阶段系数）</translation>
    </message>
    <message>
      <source>dol (direct on line)</source>
      <translation>dol（直接启动）</translation>
    </message>
    <message>
      <source>dq (two-axis electrical)</source>
      <translation>dq（双轴电气模型）</translation>
    </message>
    <message>
      <source>droop (own speed control with droop)</source>
      <translation>droop（自身带下垂的速度控制）</translation>
    </message>
    <message>
      <source>empty</source>
      <translation>空载</translation>
    </message>
    <message>
      <source>equivalent (one strand)</source>
      <translation>equivalent（等效单股）</translation>
    </message>
    <message>
      <source>fill_control</source>
      <translation>充液控制方式</translation>
    </message>
    <message>
      <source>full load</source>
      <translation>满载</translation>
    </message>
    <message>
      <source>grid, lhs, sobol or saltelli</source>
      <translation>grid、lhs、sobol 或 saltelli</translation>
    </message>
    <message>
      <source>head</source>
      <translation>机头</translation>
    </message>
    <message>
      <source>id</source>
      <translation>标识</translation>
    </message>
    <message>
      <source>idle (chain empty)</source>
      <translation>idle（空载运行）</translation>
    </message>
    <message>
      <source>load-dependent plus no-load</source>
      <translation>负载相关加空载</translation>
    </message>
    <message>
      <source>locked (cylinder held)</source>
      <translation>locked（油缸锁定）</translation>
    </message>
    <message>
      <source>model − target (RMS deviation for a series), target's unit</source>
      <translation>模型值 − 目标值（时间序列为均方根偏差），单位同目标</translation>
    </message>
    <message>
      <source>none</source>
      <translation>无</translation>
    </message>
    <message>
      <source>own (these values)</source>
      <translation>own（本处数值）</translation>
    </message>
    <message>
      <source>pressure (cylinder pressure)</source>
      <translation>pressure（油缸压力）</translation>
    </message>
    <message>
      <source>project (the tensioner's own mode)</source>
      <translation>project（张紧装置自身的模式）</translation>
    </message>
    <message>
      <source>ramp (pressure ramp)</source>
      <translation>ramp（压力斜坡）</translation>
    </message>
    <message>
      <source>refused: not counted (and left out of the fit when it copies another); merged: in the fit, but counted with the one it repeats</source>
      <translation>refused：不计入（若复制了另一目标则不参与拟合）；merged：参与拟合，但与其重复的目标合计为一个</translation>
    </message>
    <message>
      <source>residual / tolerance</source>
      <translation>残差 / 容差</translation>
    </message>
    <message>
      <source>return run</source>
      <translation>回空段</translation>
    </message>
    <message>
      <source>shearer cutting</source>
      <translation>采煤机割煤</translation>
    </message>
    <message>
      <source>simplified (catalog curve)</source>
      <translation>简化（样本特性曲线）</translation>
    </message>
    <message>
      <source>slack_tension (tail slack tension)</source>
      <translation>slack_tension（机尾松边张力）</translation>
    </message>
    <message>
      <source>slip (1 − turbine/impeller speed)</source>
      <translation>转差率（1 − 涡轮/泵轮转速）</translation>
    </message>
    <message>
      <source>source</source>
      <translation>来源</translation>
    </message>
    <message>
      <source>speed (closed loop on chain speed)</source>
      <translation>speed（链速闭环控制）</translation>
    </message>
    <message>
      <source>tail</source>
      <translation>机尾</translation>
    </message>
    <message>
      <source>torque (the master's torque × share)</source>
      <translation>torque（主机转矩 × 份额）</translation>
    </message>
    <message>
      <source>torque_curves</source>
      <translation>转矩曲线</translation>
    </message>
    <message>
      <source>toward the head</source>
      <translation>向机头</translation>
    </message>
    <message>
      <source>toward the tail</source>
      <translation>向机尾</translation>
    </message>
    <message>
      <source>transmitted torque (share of rated motor torque)</source>
      <translation>传递转矩（占电机额定转矩的百分比）</translation>
    </message>
    <message>
      <source>twin (two coupled strands)</source>
      <translation>twin（两股耦合）</translation>
    </message>
    <message>
      <source>uniform feed along the face</source>
      <translation>沿工作面均匀给料</translation>
    </message>
    <message>
      <source>upper (loaded) run</source>
      <translation>上链（重载段）</translation>
    </message>
    <message>
      <source>vfd (frequency converter)</source>
      <translation>vfd（变频器）</translation>
    </message>
    <message>
      <source>viscous, the paper's (38)</source>
      <translation>黏性阻尼，论文式 (38)</translation>
    </message>
    <message>
      <source>½ Σ (residual / tolerance)²</source>
      <translation>½ Σ (残差 / 容差)²</translation>
    </message>
    <message>
      <source>λm = T_max / T_N</source>
      <translation>λm = T_max / T_N</translation>
    </message>
    <message>
      <source>λst = T_start / T_N</source>
      <translation>λst = T_start / T_N</translation>
    </message>
  </context>
  <context>
    <name>Help</name>
    <message>
      <source>Volume 1 is the head sprocket and n/2+1 the tail sprocket; the loaded run is 2…n/2.</source>
      <translation>控制体 1 为机头链轮，n/2+1 为机尾链轮；重载段为 2…n/2。</translation>
    </message>
    <message>
      <source>F&lt;sub&gt;1&lt;/sub&gt; enters the head sprocket (the highest tension), F&lt;sub&gt;n&lt;/sub&gt; leaves it, F&lt;sub&gt;n/2+1&lt;/sub&gt; enters the tail, F&lt;sub&gt;n/2&lt;/sub&gt; leaves it.</source>
      <translation>F&lt;sub&gt;1&lt;/sub&gt; 为机头链轮趋入点张力（最大张力），F&lt;sub&gt;n&lt;/sub&gt; 为机头奔离点张力，F&lt;sub&gt;n/2+1&lt;/sub&gt; 为机尾趋入点张力，F&lt;sub&gt;n/2&lt;/sub&gt; 为机尾奔离点张力。</translation>
    </message>
    <message>
      <source>Everything inside one control volume (chain, scrapers, bulk) moves with one velocity.</source>
      <translation>同一控制体内的链条、刮板和物料以同一速度运动。</translation>
    </message>
    <message>
      <source>The coupler torque uses the impeller (motor-side) speed, so a stalled turbine still transmits torque.</source>
      <translation>液力偶合器转矩按泵轮（电动机侧）转速计算，因此涡轮堵转时仍传递转矩。</translation>
    </message>
    <message>
      <source>The gearbox output drives the sprocket rigidly; the motor model's pole-number factor is a units artefact.</source>
      <translation>减速器输出轴刚性驱动链轮；电动机模型中的极数因子只是单位换算的结果。</translation>
    </message>
    <message>
      <source>Pretension sets the initial stretch of every spring; the mean tension of a taut loop equals it.</source>
      <translation>预紧力决定各弹簧的初始伸长；张紧链环的平均张力等于预紧力。</translation>
    </message>
    <message>
      <source>Steady figures are means over the 10 s before the first event (jam, trip), else over the last 10 s.</source>
      <translation>稳态指标取第一个事件（卡链、跳闸）前 10 s 的平均值，否则取最后 10 s 的平均值。</translation>
    </message>
    <message>
      <source>shaft speeds</source>
      <translation>轴转速</translation>
    </message>
    <message>
      <source>torques</source>
      <translation>转矩</translation>
    </message>
    <message>
      <source>power</source>
      <translation>功率</translation>
    </message>
    <message>
      <source>chain tensions and forces</source>
      <translation>链条张力和力</translation>
    </message>
    <message>
      <source>chain velocity</source>
      <translation>链速</translation>
    </message>
    <message>
      <source>capacity</source>
      <translation>运量</translation>
    </message>
    <message>
      <source>angles of the face and the pans</source>
      <translation>工作面和中部槽的角度</translation>
    </message>
    <message>
      <source>AFC Studio model reference</source>
      <translation>AFC Studio 模型说明</translation>
    </message>
    <message>
      <source>After Nie, He, Yuan, Zhang &amp;amp; Li, &lt;i&gt;Novel approach to and implementation of design and analysis of armored face conveyor power train&lt;/i&gt;, Sci China Tech Sci 58(12):2153–2168, 2015. Equation numbers are the paper’s.</source>
      <translation>依据 Nie, He, Yuan, Zhang &amp;amp; Li, &lt;i&gt;Novel approach to and implementation of design and analysis of armored face conveyor power train&lt;/i&gt;（刮板输送机传动系统设计与分析的新方法及其实现），Sci China Tech Sci 58(12):2153–2168, 2015。公式编号与原文一致。</translation>
    </message>
    <message>
      <source>The full statement of the model, its assumptions and where it departs from the paper is docs/model.md in AFC Studio’s source.</source>
      <translation>模型的完整表述、假设及其与论文的不同之处见 AFC Studio 源代码中的 docs/model.md。</translation>
    </message>
    <message>
      <source>Stage 1 — preliminary design (steady state)</source>
      <translation>阶段 1 — 初步设计（稳态）</translation>
    </message>
    <message>
      <source>capacity in t/h, from the chute or from the bulk mass</source>
      <translation>运量 (t/h)，按中部槽断面或物料线质量计算</translation>
    </message>
    <message>
      <source>loaded-run resistance per metre, N/m</source>
      <translation>重载段每米运行阻力，N/m</translation>
    </message>
    <message>
      <source>return-run resistance per metre, N/m (β &gt; 0 climbs toward the head)</source>
      <translation>回空段每米运行阻力，N/m（β &gt; 0 表示向机头上行）</translation>
    </message>
    <message>
      <source>bend angle per metre of the snaked pan line, rad/m</source>
      <translation>蛇形弯曲中部槽的每米弯曲角，rad/m</translation>
    </message>
    <message>
      <source>in a bend the tension itself adds friction</source>
      <translation>在弯曲段，张力本身会附加摩擦阻力</translation>
    </message>
    <message>
      <source>one drive at the head; E = exp(μαL), a&lt;sub&gt;0&lt;/sub&gt; = C&lt;sub&gt;0&lt;/sub&gt;/(μα), a&lt;sub&gt;u&lt;/sub&gt; = C&lt;sub&gt;u&lt;/sub&gt;/(μα)</source>
      <translation>机头单驱动；E = exp(μαL)，a&lt;sub&gt;0&lt;/sub&gt; = C&lt;sub&gt;0&lt;/sub&gt;/(μα)，a&lt;sub&gt;u&lt;/sub&gt; = C&lt;sub&gt;u&lt;/sub&gt;/(μα)</translation>
    </message>
    <message>
      <source>two drives, K &gt; C&lt;sub&gt;0&lt;/sub&gt;/C&lt;sub&gt;u&lt;/sub&gt;: zero tension leaving the head</source>
      <translation>双驱动，K &gt; C&lt;sub&gt;0&lt;/sub&gt;/C&lt;sub&gt;u&lt;/sub&gt;：机头奔离点张力为零</translation>
    </message>
    <message>
      <source>two drives, K &amp;lt; C&lt;sub&gt;0&lt;/sub&gt;/C&lt;sub&gt;u&lt;/sub&gt;: zero tension leaving the tail</source>
      <translation>双驱动，K &amp;lt; C&lt;sub&gt;0&lt;/sub&gt;/C&lt;sub&gt;u&lt;/sub&gt;：机尾奔离点张力为零</translation>
    </message>
    <message>
      <source>power demand, shared by the power ratio K = P&lt;sub&gt;head&lt;/sub&gt;/P&lt;sub&gt;tail&lt;/sub&gt;</source>
      <translation>需用功率，按功率比 K = P&lt;sub&gt;机头&lt;/sub&gt;/P&lt;sub&gt;机尾&lt;/sub&gt; 分配</translation>
    </message>
    <message>
      <source>Components are drawn from the catalog with the power margin on the demand and the chain safety factor on the maximum static tension (entering the head, plus pretension).</source>
      <translation>部件从部件库中选取：电动机按需用功率乘以功率裕量，链条按最大静张力（机头趋入点张力加预紧力）乘以安全系数。</translation>
    </message>
    <message>
      <source>Stage 2 — dynamic simulation</source>
      <translation>阶段 2 — 动态仿真</translation>
    </message>
    <message>
      <source>motor torque (Kloss) for s ≤ s&lt;sub&gt;m&lt;/sub&gt;</source>
      <translation>电动机转矩（Kloss 公式），s ≤ s&lt;sub&gt;m&lt;/sub&gt;</translation>
    </message>
    <message>
      <source>breakdown slip from the catalog</source>
      <translation>由产品样本求临界转差率</translation>
    </message>
    <message>
      <source>start-up (skin effect): the critical point moves linearly toward s = 1; h from λ&lt;sub&gt;st&lt;/sub&gt;</source>
      <translation>起动过程（集肤效应）：临界点线性移向 s = 1；h 由 λ&lt;sub&gt;st&lt;/sub&gt; 求得</translation>
    </message>
    <message>
      <source>motion of the motor shaft</source>
      <translation>电动机轴运动方程</translation>
    </message>
    <message>
      <source>dq motor model: stator and rotor fluxes on two axes, sinusoidal supply</source>
      <translation>dq 电动机模型：两相轴系上的定子和转子磁链，正弦电源</translation>
    </message>
    <message>
      <source>fluid coupler; the filling schedule scales λ</source>
      <translation>液力偶合器；充液规律按比例缩放 λ</translation>
    </message>
    <message>
      <source>gearbox inertia referred to the input shaft</source>
      <translation>折算到输入轴的减速器转动惯量</translation>
    </message>
    <message>
      <source>gearbox loss, load-dependent plus no-load (in place of the paper's viscous damping)</source>
      <translation>减速器损耗：随负载变化的部分加空载部分（代替论文中的粘性阻尼）</translation>
    </message>
    <message>
      <source>gearbox motion</source>
      <translation>减速器运动方程</translation>
    </message>
    <message>
      <source>chain spring–damper j between volumes j and j+1; a chain carries no compression</source>
      <translation>控制体 j 与 j+1 之间的链条弹簧–阻尼 j；链条不承受压力</translation>
    </message>
    <message>
      <source>Karnopp stick-slip friction per run</source>
      <translation>各分支的 Karnopp 黏滑摩擦</translation>
    </message>
    <message>
      <source>the chain loop in matrix form (cyclic, rebuilt as springs go slack)</source>
      <translation>链环的矩阵形式（循环矩阵，弹簧松弛时重建）</translation>
    </message>
    <message>
      <source>Stage 3 — result evaluation</source>
      <translation>阶段 3 — 结果评价</translation>
    </message>
    <message>
      <source>Checks: chain speed and capacity, motor utilisation and head/tail load share, maximum tension with its safety factor against the breaking force, minimum tension (≤ 0 is slack chain), time to steady state, chain fatigue life (rainflow counting, Miner’s rule).</source>
      <translation>校核项目：链速和运量，电动机负载率及机头/机尾功率分配，最大张力及其相对破断载荷的安全系数，最小张力（≤ 0 即为松链），达到稳态的时间，链条疲劳寿命（雨流计数，Miner 准则）。</translation>
    </message>
    <message>
      <source>Assumptions</source>
      <translation>基本假设</translation>
    </message>
    <message>
      <source>Units</source>
      <translation>单位</translation>
    </message>
    <message>
      <source>Getting started with AFC Studio</source>
      <translation>AFC Studio 入门</translation>
    </message>
    <message>
      <source>AFC Studio designs the power train of an armored face conveyor in three stages. The SGZ1000/2000 example project is open: try the stages on it, then start your own with File ▸ New.</source>
      <translation>AFC Studio 分三个阶段设计刮板输送机的传动系统。当前已打开 SGZ1000/2000 示例项目：可先用它熟悉各阶段，再通过“文件 ▸ 新建”开始自己的项目。</translation>
    </message>
    <message>
      <source>1  Preliminary design</source>
      <translation>1  初步设计</translation>
    </message>
    <message>
      <source>Enter the conveyor, the material and the design objectives on the left. The design table on the right (capacity, resistances, tensions, power) is recomputed as you type. Pick motors, fluid couplers, gearboxes, sprockets and the chain from the catalog, then press “Use these components in the project”.</source>
      <translation>在左侧输入输送机、物料和设计目标。右侧的设计表（运量、阻力、张力、功率）随输入实时重新计算。从部件库中选取电动机、液力偶合器、减速器、链轮和链条，然后点击“将这些部件用于项目”。</translation>
    </message>
    <message>
      <source>2  Dynamic simulation</source>
      <translation>2  动态仿真</translation>
    </message>
    <message>
      <source>Check the component parameters and choose a scenario (start-up with pretension, chain jam, motor trip…). Press Run (F5): speeds, torques and chain tensions are plotted while the simulation runs; Cancel (Esc) keeps what was computed.</source>
      <translation>检查部件参数并选择工况（带预紧力起动、卡链、电动机跳闸……）。点击“运行”(F5)：仿真过程中实时绘制转速、转矩和链条张力；“取消”(Esc) 保留已计算的结果。</translation>
    </message>
    <message>
      <source>3  Result evaluation</source>
      <translation>3  结果评价</translation>
    </message>
    <message>
      <source>Each run is checked against the objectives: chain speed, capacity, motor load share, maximum tension and safety factor, slack chain, fatigue life. Compare runs, keep the comparison in the project, and export the report from File ▸ Export.</source>
      <translation>每次运行都按目标进行校核：链速、运量、电动机功率分配、最大张力与安全系数、松链、疲劳寿命。可对比多次运行、将对比保存到项目中，并通过“文件 ▸ 导出”输出报告。</translation>
    </message>
    <message>
      <source>The navigator on the left shows whether each stage is done or out of date after an edit. Help ▸ Model reference lists the equations and assumptions.</source>
      <translation>左侧导航栏显示各阶段是否已完成，或在修改后需要更新。“帮助 ▸ 模型说明”列出了公式和基本假设。</translation>
    </message>
  </context>
  <context>
    <name>design</name>
    <message>
      <source>Bulk mass on the loaded run m_b</source>
      <translation>重载段物料质量 m_b</translation>
    </message>
    <message>
      <source>Capacity from the bulk mass, Q = 3.6 m_b V</source>
      <translation>按物料线质量计算的运量 Q = 3.6 m_b V</translation>
    </message>
    <message>
      <source>Capacity from the chute, Q = 3600 A V ρ ψ</source>
      <translation>按中部槽断面计算的运量 Q = 3600 A V ρ ψ</translation>
    </message>
    <message>
      <source>Required capacity</source>
      <translation>要求运量</translation>
    </message>
    <message>
      <source>Bulk mass the target needs</source>
      <translation>目标运量所需的物料线质量</translation>
    </message>
    <message>
      <source>Chute section the target needs</source>
      <translation>目标运量所需的装载断面</translation>
    </message>
    <message>
      <source>Loaded-run resistance C0</source>
      <translation>重载段运行阻力 C0</translation>
    </message>
    <message>
      <source>Return-run resistance Cu</source>
      <translation>回空段运行阻力 Cu</translation>
    </message>
    <message>
      <source>Run length here: the conveying length L</source>
      <translation>本阶段的链道长度：输送长度 L</translation>
    </message>
    <message>
      <source>Run length in the simulation: the sprocket centre distance</source>
      <translation>仿真中的链道长度：链轮中心距</translation>
    </message>
    <message>
      <source>Simulation's sliding friction, loaded run</source>
      <translation>仿真滑动摩擦系数，重载段</translation>
    </message>
    <message>
      <source>Simulation's sliding friction, return run</source>
      <translation>仿真滑动摩擦系数，回空段</translation>
    </message>
    <message>
      <source>Loaded-run resistance, design / simulation</source>
      <translation>重载段阻力，设计 / 仿真</translation>
    </message>
    <message>
      <source>Return-run resistance, design / simulation</source>
      <translation>回空段阻力，设计 / 仿真</translation>
    </message>
    <message>
      <source>Bend angle per metre α</source>
      <translation>每米弯曲角 α</translation>
    </message>
    <message>
      <source>Total bend angle αL</source>
      <translation>总弯曲角 αL</translation>
    </message>
    <message>
      <source>Critical power ratio C0/Cu</source>
      <translation>临界功率比 C0/Cu</translation>
    </message>
    <message>
      <source>Slack point (zero tension)</source>
      <translation>最小张力点（零张力）</translation>
    </message>
    <message>
      <source>Loaded-run resistance with bends F0</source>
      <translation>含弯曲段的重载段阻力 F0</translation>
    </message>
    <message>
      <source>Return-run resistance with bends Fu</source>
      <translation>含弯曲段的回空段阻力 Fu</translation>
    </message>
    <message>
      <source>Tension entering the head</source>
      <translation>机头链轮趋入点张力</translation>
    </message>
    <message>
      <source>Tension leaving the head</source>
      <translation>机头链轮奔离点张力</translation>
    </message>
    <message>
      <source>Tension entering the tail</source>
      <translation>机尾链轮趋入点张力</translation>
    </message>
    <message>
      <source>Tension leaving the tail</source>
      <translation>机尾链轮奔离点张力</translation>
    </message>
    <message>
      <source>Total power demand P</source>
      <translation>总需用功率 P</translation>
    </message>
    <message>
      <source>Head drive share</source>
      <translation>机头驱动分担</translation>
    </message>
    <message>
      <source>Tail drive share</source>
      <translation>机尾驱动分担</translation>
    </message>
    <message>
      <source>Maximum static tension (with pretension)</source>
      <translation>最大静张力（含预紧力）</translation>
    </message>
    <message>
      <source>Chain safety factor (project's chain)</source>
      <translation>链条安全系数（项目所用链条）</translation>
    </message>
    <message>
      <source>K</source>
      <translation>K</translation>
    </message>
    <message>
      <source>from the geometry</source>
      <translation>由溜槽截面计算</translation>
    </message>
    <message>
      <source>from the material</source>
      <translation>由物料参数</translation>
    </message>
    <message>
      <source>input</source>
      <translation>输入</translation>
    </message>
    <message>
      <source>objective</source>
      <translation>目标</translation>
    </message>
    <message>
      <source>stage 2</source>
      <translation>第 2 阶段</translation>
    </message>
    <message>
      <source>Capacity</source>
      <translation>运量</translation>
    </message>
    <message>
      <source>Chain static safety factor</source>
      <translation>链条静安全系数</translation>
    </message>
    <message>
      <source>Head drive installed / demanded power</source>
      <translation>机头驱动装机 / 需求功率</translation>
    </message>
    <message>
      <source>Tail drive installed / demanded power</source>
      <translation>机尾驱动装机 / 需求功率</translation>
    </message>
    <message>
      <source>Head drive chain speed</source>
      <translation>机头驱动链速</translation>
    </message>
    <message>
      <source>Tail drive chain speed</source>
      <translation>机尾驱动链速</translation>
    </message>
    <message>
      <source>Spread of the drives' no-load chain speeds</source>
      <translation>各驱动空载链速差</translation>
    </message>
    <message>
      <source>Chain breaking force / needed</source>
      <translation>链条破断力 / 所需</translation>
    </message>
    <message>
      <source>Head drive motor rated / needed power</source>
      <translation>机头驱动电动机额定 / 所需功率</translation>
    </message>
    <message>
      <source>Tail drive motor rated / needed power</source>
      <translation>机尾驱动电动机额定 / 所需功率</translation>
    </message>
    <message>
      <source>{drive} drive installed / demanded power</source>
      <translation>{drive}驱动装机 / 需求功率</translation>
    </message>
    <message>
      <source>{drive} drive chain speed</source>
      <translation>{drive}驱动链速</translation>
    </message>
    <message>
      <source>{drive} drive motor rated / needed power</source>
      <translation>{drive}驱动电动机额定 / 所需功率</translation>
    </message>
    <message>
      <source>The design coefficients μ0 and μx are deliberately conservative: they size the drives for a worn, dirty, snaked pan line with start-up reserve. The simulation uses the equivalent sliding friction of the chain on the pans (stage 2), so it draws less power; the ratio shows by how much the design overstates the running resistance. Both stages add the bend friction μ·α·T of the snaked face, but on different lengths: the design on the conveying length, the simulation on the sprocket centre distance, where the chain lies in the pans.</source>
      <translation>设计系数 μ0 和 μx 有意取得保守：按磨损、脏污、弯曲的溜槽并留有起动余量来确定驱动。仿真采用链条在溜槽上的等效滑动摩擦（阶段 2），因此所需功率较小；该比值表示设计高估运行阻力的程度。两个阶段都计入弯曲工作面的弯曲摩擦 μ·α·T，但所用长度不同：设计按输送长度，仿真按链轮中心距（链条位于溜槽内的长度）。</translation>
    </message>
    <message>
      <source>Q = 3.6 m_b V with {mass:.1f} kg/m at {speed:.3f} m/s, the mean chain speed of the project's drives running with its friction (the target {target:g} m/s only sizes the design)</source>
      <translation>Q = 3.6 m_b V，{mass:.1f} kg/m，{speed:.3f} m/s：项目各驱动在其自身摩擦下运行的平均链速（目标 {target:g} m/s 仅用于设计选型）</translation>
    </message>
    <message>
      <source>no-load chain speeds (synchronous motor speed, ratio, pitch radius): {speeds}</source>
      <translation>空载链速（电机同步转速、传动比、节圆半径）：{speeds}</translation>
    </message>
    <message>
      <source>; {fast} {compare} {slow}: the fastest drives take the load and the slowest are dragged as generators</source>
      <translation>；{fast} {compare} {slow}：最快的驱动承担负载，最慢的驱动被拖动成为发电机</translation>
    </message>
    <message>
      <source>{first}{then}</source>
      <translation>{first}{then}</translation>
    </message>
    <message>
      <source>{first}, {then}</source>
      <translation>{first}，{then}</translation>
    </message>
    <message>
      <source>{drive} {speed:.3f} m/s</source>
      <translation>{drive} {speed:.3f} m/s</translation>
    </message>
    <message>
      <source>Head</source>
      <translation>机头</translation>
    </message>
    <message>
      <source>Tail</source>
      <translation>机尾</translation>
    </message>
    <message>
      <source>{label} {number}</source>
      <translation>{label} {number}</translation>
    </message>
    <message>
      <source>{detail} — too small (below 1 ×)</source>
      <translation>{detail} —— 偏小（低于 1 倍）</translation>
    </message>
    <message>
      <source>{detail} — oversized (above {factor:g} ×)</source>
      <translation>{detail} —— 偏大（超过 {factor:g} 倍）</translation>
    </message>
    <message>
      <source>{chain}: {breaking:.0f} kN breaking over {tension:.0f} kN maximum static tension</source>
      <translation>{chain}：破断载荷 {breaking:.0f} kN / 最大静张力 {tension:.0f} kN</translation>
    </message>
    <message>
      <source>{motor}: {installed:g} kW installed for {demand:.0f} kW demanded</source>
      <translation>{motor}：装机 {installed:g} kW，需求 {demand:.0f} kW</translation>
    </message>
    <message>
      <source>running with the project's friction: motor {rpm:.0f} r/min, coupler slip {slip:.1f} %, ratio {ratio:.2f}, pitch radius {radius:g} m</source>
      <translation>在项目摩擦下运行：电机 {rpm:.0f} r/min，耦合器滑差 {slip:.1f} %，传动比 {ratio:.2f}，节圆半径 {radius:g} m</translation>
    </message>
    <message>
      <source>{motor}: {installed:g} kW for {need:.0f} kW needed ({margin:g} × {demand:.0f} kW demanded)</source>
      <translation>{motor}：{installed:g} kW，所需 {need:.0f} kW（{margin:g} × 需求 {demand:.0f} kW）</translation>
    </message>
    <message>
      <source>{chain}: {breaking:.0f} kN breaking for {need:.0f} kN needed</source>
      <translation>{chain}：破断载荷 {breaking:.0f} kN，所需 {need:.0f} kN</translation>
    </message>
    <message>
      <source>{first}; {then}</source>
      <translation>{first}；{then}</translation>
    </message>
    <message>
      <source>{reason} — {warning}</source>
      <translation>{reason}——{warning}</translation>
    </message>
    <message>
      <source>chosen by the user; {check}</source>
      <translation>用户指定；{check}</translation>
    </message>
    <message>
      <source>chosen by the user; {check} — too weak</source>
      <translation>用户指定；{check}——强度不足</translation>
    </message>
    <message>
      <source>chosen by the user; {check} — does not fit</source>
      <translation>用户指定；{check}——不符合要求</translation>
    </message>
    <message>
      <source>chosen by the user; {speed}; {torque} — overloaded</source>
      <translation>用户指定；{speed}；{torque}——过载</translation>
    </message>
    <message>
      <source>chosen by the user; {speed}; {torque}</source>
      <translation>用户指定；{speed}；{torque}</translation>
    </message>
    <message>
      <source>chosen by the user; not checked (no motor)</source>
      <translation>用户指定；未校核（无电动机）</translation>
    </message>
    <message>
      <source>oversized: {what} {offered:.4g} {unit} is {ratio:.2f} × the {needed:.4g} {unit} needed (more than {factor:g} ×); {why}</source>
      <translation>选型过大：{what} {offered:.4g} {unit} 是所需 {needed:.4g} {unit} 的 {ratio:.2f} 倍（超过 {factor:g} 倍）；{why}</translation>
    </message>
    <message>
      <source>chosen by the user</source>
      <translation>用户指定</translation>
    </message>
    <message>
      <source>nothing smaller in the catalog meets the rules</source>
      <translation>样本库中没有更小的规格满足要求</translation>
    </message>
    <message>
      <source>breaking force</source>
      <translation>破断载荷</translation>
    </message>
    <message>
      <source>rated power</source>
      <translation>额定功率</translation>
    </message>
    <message>
      <source>top of the rated power range</source>
      <translation>额定功率范围上限</translation>
    </message>
    <message>
      <source>rated output torque</source>
      <translation>额定输出转矩</translation>
    </message>
    <message>
      <source>breaking force {breaking:.0f} kN / maximum static tension {tension:.0f} kN = safety factor {factor:.2f} {compare} required {need:g} ({sharing})</source>
      <translation>破断载荷 {breaking:.0f} kN / 最大静张力 {tension:.0f} kN = 安全系数 {factor:.2f} {compare} 要求值 {need:g}（{sharing}）</translation>
    </message>
    <message>
      <source>{strands} strands share it equally, {each:.0f} kN each against {per_strand:.0f} kN per strand</source>
      <translation>{strands} 股链均分张力，每股 {each:.0f} kN，每股破断载荷 {per_strand:.0f} kN</translation>
    </message>
    <message>
      <source>single strand</source>
      <translation>单股链</translation>
    </message>
    <message>
      <source>no sprocket in the catalog takes the chains that break above {need:.0f} kN ({chains})</source>
      <translation>样本库中没有链轮适配破断载荷高于 {need:.0f} kN 的链条（{chains}）</translation>
    </message>
    <message>
      <source>no chain in the catalog breaks above {need:.0f} kN; {offer}</source>
      <translation>样本库中没有破断载荷高于 {need:.0f} kN 的链条；{offer}</translation>
    </message>
    <message>
      <source>the strongest is {name}, {force:.0f} kN</source>
      <translation>最强的是 {name}，{force:.0f} kN</translation>
    </message>
    <message>
      <source>it has none</source>
      <translation>样本库中没有链条</translation>
    </message>
    <message>
      <source>lightest chain ({mass:g} kg/m) that is strong enough: {check}</source>
      <translation>强度足够的最轻链条（{mass:g} kg/m）：{check}</translation>
    </message>
    <message>
      <source>no chain_grades row for grade {grade!r}: the project's fatigue S-N curve is kept; add the grade to the catalog to use its curve</source>
      <translation>chain_grades 中没有等级 {grade!r} 的记录：沿用项目的疲劳 S-N 曲线；将该等级加入样本库即可使用其曲线</translation>
    </message>
    <message>
      <source>fatigue S-N curve of {grade!r}: Δσ_ref {range:g} MPa at {cycles:g} cycles, m = {slope:g}, limit {limit:g} MPa</source>
      <translation>{grade!r} 的疲劳 S-N 曲线：{cycles:g} 次循环时 Δσ_ref {range:g} MPa，m = {slope:g}，疲劳极限 {limit:g} MPa</translation>
    </message>
    <message>
      <source>rated {rated:g} kW {compare} {margin:g} × {demand:.0f} kW = {need:.0f} kW, {voltage:g} V {frequency:g} Hz</source>
      <translation>额定 {rated:g} kW {compare} {margin:g} × {demand:.0f} kW = {need:.0f} kW，{voltage:g} V {frequency:g} Hz</translation>
    </message>
    <message>
      <source>{check} (the supply is {voltage:g} V {frequency:g} Hz)</source>
      <translation>{check}（供电为 {voltage:g} V {frequency:g} Hz）</translation>
    </message>
    <message>
      <source>no {frequency:g} Hz motor in the catalog is rated ≥ {need:.0f} kW at the supply's {voltage:g} V (largest there: {largest:g} kW); a layout with more drives shares the power (afc-studio design --layout)</source>
      <translation>样本库中没有供电电压 {voltage:g} V 下额定功率 ≥ {need:.0f} kW 的 {frequency:g} Hz 电动机（该电压下最大 {largest:g} kW）；驱动更多的布置可分担功率（afc-studio design --layout）</translation>
    </message>
    <message>
      <source>smallest at the supply's {voltage:g} V: {check}</source>
      <translation>供电电压 {voltage:g} V 下的最小规格：{check}</translation>
    </message>
    <message>
      <source>rated {low:.0f}–{high:.0f} kW at {speed:g} r/min covers the {power:g} kW motor</source>
      <translation>{speed:g} r/min 时额定 {low:.0f}–{high:.0f} kW，覆盖 {power:g} kW 电动机</translation>
    </message>
    <message>
      <source>rated {low:.0f}–{high:.0f} kW at {speed:g} r/min does not cover the {power:g} kW motor</source>
      <translation>{speed:g} r/min 时额定 {low:.0f}–{high:.0f} kW，不覆盖 {power:g} kW 电动机</translation>
    </message>
    <message>
      <source>needs a motor first</source>
      <translation>需先选定电动机</translation>
    </message>
    <message>
      <source>needs a sprocket first</source>
      <translation>需先选定链轮</translation>
    </message>
    <message>
      <source>needs a chain first</source>
      <translation>需先选定链条</translation>
    </message>
    <message>
      <source>needs a gearbox first</source>
      <translation>需先选定减速器</translation>
    </message>
    <message>
      <source>no coupler in the catalog is rated for {power:g} kW at {speed:g} r/min</source>
      <translation>样本库中没有 {speed:g} r/min 时额定 {power:g} kW 的液力偶合器</translation>
    </message>
    <message>
      <source>valve-regulated</source>
      <translation>阀控充液</translation>
    </message>
    <message>
      <source>constant fill</source>
      <translation>恒定充液</translation>
    </message>
    <message>
      <source>{control}, smallest that fits: {check}</source>
      <translation>{control}，满足要求的最小规格：{check}</translation>
    </message>
    <message>
      <source>rated output {rated:g} kN·m {compare} motor torque × ratio × η = {torque:.0f} kN·m</source>
      <translation>额定输出 {rated:g} kN·m {compare} 电动机转矩 × 传动比 × η = {torque:.0f} kN·m</translation>
    </message>
    <message>
      <source>ratio {ratio:.2f} with pitch radius {radius:g} m gives {speed:.3f} m/s at {rpm:g} r/min, {error:+.1f} % from the target {target:g} m/s</source>
      <translation>传动比 {ratio:.2f}、节圆半径 {radius:g} m，在 {rpm:g} r/min 时链速 {speed:.3f} m/s，偏离目标 {target:g} m/s {error:+.1f} %</translation>
    </message>
    <message>
      <source>smallest that gives the target chain speed ± {tolerance:g} %</source>
      <translation>达到目标链速 ± {tolerance:g} % 的最小规格</translation>
    </message>
    <message>
      <source>{rule}, with every drive's no-load chain speed within {spread:g} % of the others'</source>
      <translation>{rule}，各驱动空载链速相差不超过 {spread:g} %</translation>
    </message>
    <message>
      <source>{reason}; the drives' no-load chain speeds do not agree within {spread:g} %</source>
      <translation>{reason}；各驱动空载链速相差超过 {spread:g} %</translation>
    </message>
    <message>
      <source>{rule}; no choice gives every drive the same no-load chain speed (within {spread:g} %): choose the gearboxes or sprockets yourself</source>
      <translation>{rule}；没有任何组合能使各驱动空载链速一致（相差不超过 {spread:g} %）：请自行选择减速器或链轮</translation>
    </message>
    <message>
      <source>closest to the target chain speed (none within ± {tolerance:g} %)</source>
      <translation>最接近目标链速（无一在 ± {tolerance:g} % 以内）</translation>
    </message>
    <message>
      <source>{rule}: {speed}; {torque}</source>
      <translation>{rule}：{speed}；{torque}</translation>
    </message>
    <message>
      <source>no gearbox in the catalog carries the {power:g} kW motor's torque (largest rated output {largest:g} kN·m)</source>
      <translation>样本库中没有减速器能承受 {power:g} kW 电动机的转矩（最大额定输出 {largest:g} kN·m）</translation>
    </message>
    <message>
      <source>no sprocket in the catalog takes the {chain}</source>
      <translation>样本库中没有适配 {chain} 的链轮</translation>
    </message>
    <message>
      <source>the {end} shaft's sprocket, shared with the {end}'s first drive; {teeth} teeth</source>
      <translation>{end}轴的链轮，与{end}第一台驱动共用；{teeth} 齿</translation>
    </message>
    <message>
      <source>chosen by the user; takes the {chain}; pitch radius {radius:g} m</source>
      <translation>用户指定；适配 {chain}；节圆半径 {radius:g} m</translation>
    </message>
    <message>
      <source>chosen by the user; does not take the {chain}; pitch radius {radius:g} m</source>
      <translation>用户指定；不适配 {chain}；节圆半径 {radius:g} m</translation>
    </message>
    <message>
      <source>takes the {chain}, {teeth} teeth; pitch radius {radius:g} m gives the chain speed closest to {target:g} m/s</source>
      <translation>适配 {chain}，{teeth} 齿；节圆半径 {radius:g} m 使链速最接近 {target:g} m/s</translation>
    </message>
    <message>
      <source>chain</source>
      <translation>链条</translation>
    </message>
    <message>
      <source>head</source>
      <translation>机头</translation>
    </message>
    <message>
      <source>tail</source>
      <translation>机尾</translation>
    </message>
  </context>
  <context>
    <name>PlotItem</name>
    <message>
      <source>Plot Options</source>
      <translation>绘图选项</translation>
    </message>
    <message>
      <source>Transforms</source>
      <translation>变换</translation>
    </message>
    <message>
      <source>Downsample</source>
      <translation>降采样</translation>
    </message>
    <message>
      <source>Average</source>
      <translation>平均</translation>
    </message>
    <message>
      <source>Alpha</source>
      <translation>透明度</translation>
    </message>
    <message>
      <source>Grid</source>
      <translation>网格</translation>
    </message>
    <message>
      <source>Points</source>
      <translation>数据点</translation>
    </message>
  </context>
  <context>
    <name>Form</name>
    <message>
      <source>PyQtGraph</source>
      <translation>PyQtGraph</translation>
    </message>
    <message>
      <source>Display averages of the curves displayed in this plot. The parameter list allows you to choose parameters to average over (if any are available).</source>
      <translation>显示本图中各曲线的平均值。可在参数列表中选择用于求平均的参数（如有）。</translation>
    </message>
    <message>
      <source>Average</source>
      <translation>平均</translation>
    </message>
    <message>
      <source>Plot only the portion of each curve that is visible. This assumes X values are uniformly spaced.</source>
      <translation>只绘制每条曲线的可见部分。此功能假定 X 值等间距。</translation>
    </message>
    <message>
      <source>Clip to View</source>
      <translation>裁剪到视图</translation>
    </message>
    <message>
      <source>If multiple curves are displayed in this plot, check this box to limit the number of traces that are displayed.</source>
      <translation>本图显示多条曲线时，勾选此项以限制显示的曲线数量。</translation>
    </message>
    <message>
      <source>Max Traces:</source>
      <translation>最多曲线数：</translation>
    </message>
    <message>
      <source>Downsample</source>
      <translation>降采样</translation>
    </message>
    <message>
      <source>Downsample by drawing a saw wave that follows the min and max of the original data. This method produces the best visual representation of the data but is slower.</source>
      <translation>按原始数据的最小值和最大值绘制锯齿波来降采样。此方法显示效果最好，但较慢。</translation>
    </message>
    <message>
      <source>Peak</source>
      <translation>峰值</translation>
    </message>
    <message>
      <source>If multiple curves are displayed in this plot, check "Max Traces" and set this value to limit the number of traces that are displayed.</source>
      <translation>本图显示多条曲线时，勾选“最多曲线数”并设置此值，以限制显示的曲线数量。</translation>
    </message>
    <message>
      <source>If MaxTraces is checked, remove curves from memory after they are hidden (saves memory, but traces can not be un-hidden).</source>
      <translation>勾选“最多曲线数”时，曲线隐藏后即从内存中移除（节省内存，但无法再显示）。</translation>
    </message>
    <message>
      <source>Forget hidden traces</source>
      <translation>丢弃隐藏的曲线</translation>
    </message>
    <message>
      <source>Downsample by taking the mean of N samples.</source>
      <translation>取 N 个样本的平均值来降采样。</translation>
    </message>
    <message>
      <source>Mean</source>
      <translation>平均值</translation>
    </message>
    <message>
      <source>Downsample by taking the first of N samples. This method is fastest and least accurate.</source>
      <translation>取 N 个样本中的第一个来降采样。此方法最快，但最不准确。</translation>
    </message>
    <message>
      <source>Subsample</source>
      <translation>抽样</translation>
    </message>
    <message>
      <source>Automatically downsample data based on the visible range. This assumes X values are uniformly spaced.</source>
      <translation>根据可见范围自动降采样。此功能假定 X 值等间距。</translation>
    </message>
    <message>
      <source>Auto</source>
      <translation>自动</translation>
    </message>
    <message>
      <source>Downsample data before plotting. (plot every Nth sample)</source>
      <translation>绘图前先降采样（每 N 个样本绘制一个）。</translation>
    </message>
    <message>
      <source>x</source>
      <translation>x</translation>
    </message>
    <message>
      <source>Log X</source>
      <translation>X 对数</translation>
    </message>
    <message>
      <source>dy/dx</source>
      <translation>dy/dx</translation>
    </message>
    <message>
      <source>Y vs. Y'</source>
      <translation>Y 对 Y'</translation>
    </message>
    <message>
      <source>Power Spectrum (FFT)</source>
      <translation>功率谱 (FFT)</translation>
    </message>
    <message>
      <source>Log Y</source>
      <translation>Y 对数</translation>
    </message>
    <message>
      <source>Subtract Mean</source>
      <translation>减去平均值</translation>
    </message>
    <message>
      <source>Points</source>
      <translation>数据点</translation>
    </message>
    <message>
      <source>Show X Grid</source>
      <translation>显示 X 网格</translation>
    </message>
    <message>
      <source>Show Y Grid</source>
      <translation>显示 Y 网格</translation>
    </message>
    <message>
      <source>Opacity</source>
      <translation>不透明度</translation>
    </message>
    <message>
      <source>Alpha</source>
      <translation>透明度</translation>
    </message>
    <message>
      <source>Link Axis:</source>
      <translation>关联坐标轴：</translation>
    </message>
    <message>
      <source>&lt;html&gt;&lt;head/&gt;&lt;body&gt;&lt;p&gt;Links this axis with another view. When linked, both views will display the same data range.&lt;/p&gt;&lt;/body&gt;&lt;/html&gt;</source>
      <translation>&lt;html&gt;&lt;head/&gt;&lt;body&gt;&lt;p&gt;将此坐标轴与另一视图关联。关联后，两个视图显示相同的数据范围。&lt;/p&gt;&lt;/body&gt;&lt;/html&gt;</translation>
    </message>
    <message>
      <source>&lt;html&gt;&lt;head/&gt;&lt;body&gt;&lt;p&gt;Percent of data to be visible when auto-scaling. It may be useful to decrease this value for data with spiky noise.&lt;/p&gt;&lt;/body&gt;&lt;/html&gt;</source>
      <translation>&lt;html&gt;&lt;head/&gt;&lt;body&gt;&lt;p&gt;自动缩放时可见数据的百分比。数据含尖峰噪声时，可适当减小此值。&lt;/p&gt;&lt;/body&gt;&lt;/html&gt;</translation>
    </message>
    <message>
      <source>%</source>
      <translation>%</translation>
    </message>
    <message>
      <source>&lt;html&gt;&lt;head/&gt;&lt;body&gt;&lt;p&gt;Automatically resize this axis whenever the displayed data is changed.&lt;/p&gt;&lt;/body&gt;&lt;/html&gt;</source>
      <translation>&lt;html&gt;&lt;head/&gt;&lt;body&gt;&lt;p&gt;显示的数据变化时自动调整此坐标轴的范围。&lt;/p&gt;&lt;/body&gt;&lt;/html&gt;</translation>
    </message>
    <message>
      <source>&lt;html&gt;&lt;head/&gt;&lt;body&gt;&lt;p&gt;Set the range for this axis manually. This disables automatic scaling. &lt;/p&gt;&lt;/body&gt;&lt;/html&gt;</source>
      <translation>&lt;html&gt;&lt;head/&gt;&lt;body&gt;&lt;p&gt;手动设置此坐标轴的范围，并关闭自动缩放。&lt;/p&gt;&lt;/body&gt;&lt;/html&gt;</translation>
    </message>
    <message>
      <source>Manual</source>
      <translation>手动</translation>
    </message>
    <message>
      <source>&lt;html&gt;&lt;head/&gt;&lt;body&gt;&lt;p&gt;Minimum value to display for this axis.&lt;/p&gt;&lt;/body&gt;&lt;/html&gt;</source>
      <translation>&lt;html&gt;&lt;head/&gt;&lt;body&gt;&lt;p&gt;此坐标轴显示的最小值。&lt;/p&gt;&lt;/body&gt;&lt;/html&gt;</translation>
    </message>
    <message>
      <source>0</source>
      <translation>0</translation>
    </message>
    <message>
      <source>&lt;html&gt;&lt;head/&gt;&lt;body&gt;&lt;p&gt;Maximum value to display for this axis.&lt;/p&gt;&lt;/body&gt;&lt;/html&gt;</source>
      <translation>&lt;html&gt;&lt;head/&gt;&lt;body&gt;&lt;p&gt;此坐标轴显示的最大值。&lt;/p&gt;&lt;/body&gt;&lt;/html&gt;</translation>
    </message>
    <message>
      <source>&lt;html&gt;&lt;head/&gt;&lt;body&gt;&lt;p&gt;Inverts the display of this axis. (+y points downward instead of upward)&lt;/p&gt;&lt;/body&gt;&lt;/html&gt;</source>
      <translation>&lt;html&gt;&lt;head/&gt;&lt;body&gt;&lt;p&gt;反转此坐标轴的显示方向（+y 向下而非向上）。&lt;/p&gt;&lt;/body&gt;&lt;/html&gt;</translation>
    </message>
    <message>
      <source>Invert Axis</source>
      <translation>反转坐标轴</translation>
    </message>
    <message>
      <source>&lt;html&gt;&lt;head/&gt;&lt;body&gt;&lt;p&gt;Enables mouse interaction (panning, scaling) for this axis.&lt;/p&gt;&lt;/body&gt;&lt;/html&gt;</source>
      <translation>&lt;html&gt;&lt;head/&gt;&lt;body&gt;&lt;p&gt;允许用鼠标操作此坐标轴（平移、缩放）。&lt;/p&gt;&lt;/body&gt;&lt;/html&gt;</translation>
    </message>
    <message>
      <source>Mouse Enabled</source>
      <translation>允许鼠标操作</translation>
    </message>
    <message>
      <source>&lt;html&gt;&lt;head/&gt;&lt;body&gt;&lt;p&gt;When checked, the axis will only auto-scale to data that is visible along the orthogonal axis.&lt;/p&gt;&lt;/body&gt;&lt;/html&gt;</source>
      <translation>&lt;html&gt;&lt;head/&gt;&lt;body&gt;&lt;p&gt;勾选后，此坐标轴只按另一坐标轴方向上可见的数据自动缩放。&lt;/p&gt;&lt;/body&gt;&lt;/html&gt;</translation>
    </message>
    <message>
      <source>Visible Data Only</source>
      <translation>仅可见数据</translation>
    </message>
    <message>
      <source>&lt;html&gt;&lt;head/&gt;&lt;body&gt;&lt;p&gt;When checked, the axis will automatically pan to center on the current data, but the scale along this axis will not change.&lt;/p&gt;&lt;/body&gt;&lt;/html&gt;</source>
      <translation>&lt;html&gt;&lt;head/&gt;&lt;body&gt;&lt;p&gt;勾选后，此坐标轴自动平移以使当前数据居中，但其比例不变。&lt;/p&gt;&lt;/body&gt;&lt;/html&gt;</translation>
    </message>
    <message>
      <source>Auto Pan Only</source>
      <translation>仅自动平移</translation>
    </message>
  </context>
  <context>
    <name>ViewBox</name>
    <message>
      <source>ViewBox options</source>
      <translation>视图选项</translation>
    </message>
    <message>
      <source>View All</source>
      <translation>显示全部</translation>
    </message>
    <message>
      <source>Mouse Mode</source>
      <translation>鼠标模式</translation>
    </message>
    <message>
      <source>3 button</source>
      <translation>三键</translation>
    </message>
    <message>
      <source>1 button</source>
      <translation>单键</translation>
    </message>
    <message>
      <source>axis</source>
      <translation>轴</translation>
    </message>
  </context>
  <context>
    <name>GraphicsScene</name>
    <message>
      <source>Export...</source>
      <translation>导出…</translation>
    </message>
  </context>
</TS>
