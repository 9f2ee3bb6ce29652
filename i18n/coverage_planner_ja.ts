<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="ja_JP">
    <context>
        <name>CoveragePlanner</name>
        <message>
            <source>no UAV path enters a NO_FLY area or its clearance</source>
            <translation>どのUAV経路も飛行禁止区域とその離隔距離に入らない</translation>
        </message>
        <message>
            <source>no take-off or landing within the NO_FLY clearance</source>
            <translation>飛行禁止区域の離隔距離内で離着陸しない</translation>
        </message>
        <message>
            <source>coverage of the coverable area</source>
            <translation>散布可能面積の被覆率</translation>
        </message>
        <message>
            <source>overspray</source>
            <translation>区域外散布</translation>
        </message>
        <message>
            <source>every trail flown once, by one UAV, within both limits</source>
            <translation>各散布経路を 1 機の UAV が 1 回だけ、両方の制限内で飛行</translation>
        </message>
        <message>
            <source>longest spray of a sortie</source>
            <translation>1 回の飛行で最長の散布距離</translation>
        </message>
        <message>
            <source>UAV-car distance at every moment</source>
            <translation>常時の UAV–車両間距離</translation>
        </message>
        <message>
            <source>battery and tank (timeline)</source>
            <translation>バッテリーとタンク（タイムライン）</translation>
        </message>
        <message>
            <source>car on the roads</source>
            <translation>車両が道路上にあること</translation>
        </message>
        <message>
            <source>times never run backwards</source>
            <translation>時刻が逆行しないこと</translation>
        </message>
        <message>
            <source>trails inside the sprayable area</source>
            <translation>散布経路が散布可能区域内にあること</translation>
        </message>
        <message>
            <source>longest flight of a sortie</source>
            <translation>1 回の飛行で最長の飛行距離</translation>
        </message>
        <message>
            <source>longest flight of a sortie, braking for corners</source>
            <translation>1出撃の最長飛行時間（コーナーでの減速を含む）</translation>
        </message>
        <message>
            <source>The Python package '{package}' is not installed in the Python that runs QGIS. Install it from Plugins &gt; Coverage planner &gt; Install Python packages… (outside QGIS: pip install -r requirements.txt).</source>
            <translation>Python パッケージ '{package}' が QGIS を動かす Python にインストールされていません。プラグイン &gt; 散布計画ツール &gt; Python パッケージのインストール… からインストールしてください（QGIS の外では: pip install -r requirements.txt）。</translation>
        </message>
        <message>
            <source>{name} must be a number greater than 0 (got {value!r}).</source>
            <translation>{name} は 0 より大きい数値でなければなりません（入力値: {value!r}）。</translation>
        </message>
        <message>
            <source>{name} is {shown} {unit}; no spraying UAV comes near that (at most {top:g} {unit} is accepted): enter {name} in {unit}.</source>
            <translation>{name} が {shown} {unit} です。これに近い散布用 UAV はありません（上限 {top:g} {unit}）。{name} は {unit} 単位で入力してください。</translation>
        </message>
        <message>
            <source>NUM_UAVS must be a whole number of at least 1 (got {value!r}).</source>
            <translation>NUM_UAVS は 1 以上の整数でなければなりません（入力値: {value!r}）。</translation>
        </message>
        <message>
            <source>SPRAY_TIME ({spray:g} min) cannot exceed FLIGHT_TIME ({flight:g} min): spraying is part of the flight.</source>
            <translation>SPRAY_TIME（{spray:g} 分）は FLIGHT_TIME（{flight:g} 分）を超えられません。散布は飛行の一部です。</translation>
        </message>
        <message>
            <source>RESERVE must be between 0 and 90 % of FLIGHT_TIME (got {value!r}).</source>
            <translation>RESERVE は FLIGHT_TIME の 0～90 % でなければなりません（入力値: {value!r}）。</translation>
        </message>
        <message>
            <source>SWATH_WIDTH must be greater than 0 m (got {value!r}).</source>
            <translation>SWATH_WIDTH は 0 m より大きくなければなりません（入力値: {value!r}）。</translation>
        </message>
        <message>
            <source>Nothing is left to spray: the obstacles cover every field.</source>
            <translation>散布する場所が残っていません。散布禁止区域がすべての圃場を覆っています。</translation>
        </message>
        <message>
            <source>The depot's piece of the road network has no place where the car may park.</source>
            <translation>デポのある道路網の部分に、車両が駐車できる場所がありません。</translation>
        </message>
        <message>
            <source>Canceled by the user; nothing was written.</source>
            <translation>ユーザーが中止しました。何も書き出していません。</translation>
        </message>
        <message>
            <source>Nothing is left to spray: COMPLETED and SPRAYED cover the fields ({done:,.0f} m² of {total:,.0f} m² sprayed; {sliver:,.0f} m² in pieces narrower than one swath left as they are). The mission is finished, so no plan was written. If ground is still to spray, check COMPLETED (a sub-area named that was not finished) and SPRAYED (a polygon wider than the ground sprayed).</source>
            <translation>散布する場所が残っていません。COMPLETED と SPRAYED が圃場を覆っています（{total:,.0f} m² のうち {done:,.0f} m² が散布済み。散布幅 1 本より狭い {sliver:,.0f} m² はそのまま残します）。作業は終わっているので、計画は書き出しませんでした。まだ散布する地面があるなら、COMPLETED（終わっていない作業区画を挙げていないか）と SPRAYED（散布した地面より広いポリゴンでないか）を確かめてください。</translation>
        </message>
        <message>
            <source>none</source>
            <translation>なし</translation>
        </message>
        <message>
            <source>{layer} feature {fid}: {name} is {value!r}, not a whole number: give the layer planmission wrote, with its attributes as written.</source>
            <translation>{layer} の地物 {fid}: {name} が {value!r} で、整数ではありません。planmission が書き出したレイヤを、属性をそのままにして与えてください。</translation>
        </message>
        <message>
            <source>{layer} feature {fid}: {name} is {value!r}, not a number: give the layer planmission wrote, with its attributes as written.</source>
            <translation>{layer} の地物 {fid}: {name} が {value!r} で、数値ではありません。planmission が書き出したレイヤを、属性をそのままにして与えてください。</translation>
        </message>
        <message>
            <source>{layer} has no features: give the UAV_PATHS layer of the plan being resumed (planmission's, or replanremaining's).</source>
            <translation>{layer} に地物がありません。再開する計画の UAV_PATHS レイヤ（planmission または replanremaining の出力）を与えてください。</translation>
        </message>
        <message>
            <source>{layer} has no features: give the TRAILS layer of the plan being resumed (planmission's, or replanremaining's).</source>
            <translation>{layer} に地物がありません。再開する計画の TRAILS レイヤ（planmission または replanremaining の出力）を与えてください。</translation>
        </message>
        <message>
            <source>CAR_POSITION cannot be placed in the FIELDS CRS (its coordinates do not transform): check the CAR_POSITION layer's CRS (Layer Properties &gt; Source), or leave CAR_POSITION empty (the car then starts at the landing stop of the last completed sortie).</source>
            <translation>CAR_POSITION を FIELDS の座標参照系に置けません（座標を変換できません）。CAR_POSITION レイヤの座標参照系を確かめるか（レイヤプロパティ &gt; ソース）、CAR_POSITION を空にしてください（車両は最後に済んだ飛行の着陸地点から出発します）。</translation>
        </message>
        <message>
            <source>CAR_POSITION is {km:,.1f} km from the nearest drivable road of ROADS: put the point where the car stands, on the farm's roads (or check its layer's CRS), or leave CAR_POSITION empty (the car then starts at the landing stop of the last completed sortie).</source>
            <translation>CAR_POSITION は ROADS の走行できる最寄りの道路から {km:,.1f} km 離れています。点を車両がいる場所（圃場の道路上）に置くか（またはレイヤの座標参照系を確かめるか）、CAR_POSITION を空にしてください（車両は最後に済んだ飛行の着陸地点から出発します）。</translation>
        </message>
        <message>
            <source>Resumed mission: done and left</source>
            <translation>再開した作業: 済んだ作業と残り</translation>
        </message>
        <message>
            <source>Times (M) run from the restart: the car leaves where it stands at 0 min. Sub-area and trail ids continue after the plan's.</source>
            <translation>時刻（M）は再開から数えます。車両が今いる場所を出るのが 0 分です。作業区画と散布経路の番号は計画の番号の続きです。</translation>
        </message>
        <message>
            <source>{layer} feature {fid} has no line: give the layer planmission wrote, as written.</source>
            <translation>{layer} の地物 {fid} にラインがありません。planmission が書き出したレイヤをそのまま与えてください。</translation>
        </message>
        <message>
            <source>{layer} has two sorties of sub-area {sid}, UAV {uav} (features {a} and {b}): give the UAV paths of one plan (layers of two plans merged must not repeat a sub-area).</source>
            <translation>{layer} に作業区画 {sid}、UAV {uav} の飛行が 2 つあります（地物 {a} と {b}）。1 つの計画の UAV 飛行経路を与えてください（2 つの計画を結合したレイヤでは、作業区画の番号が重なってはいけません）。</translation>
        </message>
        <message>
            <source>{trails} feature {fid} belongs to sub-area {sid}, UAV {uav}, but {paths} has no such sortie: give the TRAILS and UAV_PATHS of the same plan.</source>
            <translation>{trails} の地物 {fid} は作業区画 {sid}、UAV {uav} のものですが、{paths} にその飛行がありません。同じ計画の TRAILS と UAV_PATHS を与えてください。</translation>
        </message>
        <message>
            <source>Sortie {sid}:{uav} sprays {spray:,.1f} m by {paths} (feature {fid}) but its trails in {trails} add up to {got:,.1f} m: give the TRAILS and UAV_PATHS of the same plan.</source>
            <translation>飛行 {sid}:{uav} の散布距離は {paths}（地物 {fid}）では {spray:,.1f} m ですが、{trails} にあるその散布経路の合計は {got:,.1f} m です。同じ計画の TRAILS と UAV_PATHS を与えてください。</translation>
        </message>
        <message>
            <source>COMPLETED: '{token}' is neither a sub-area id (3), a range of them (1-3) nor a sortie as sub-area:UAV (4:2). Write what was done as comma-separated entries, e.g. 1,2,3,4:1,4:2.</source>
            <translation>COMPLETED: '{token}' は作業区画の番号（3）、その範囲（1-3）、作業区画:UAV の飛行（4:2）のどれでもありません。済んだ作業をカンマ区切りで書いてください。例: 1,2,3,4:1,4:2</translation>
        </message>
        <message>
            <source>COMPLETED names sub-area {sid}, but {paths} has no sortie of sub-area {sid} (its sub-areas are {have}): check the ids against the plan's SUBAREAS, or give the UAV paths of the plan being resumed.</source>
            <translation>COMPLETED が作業区画 {sid} を挙げていますが、{paths} に作業区画 {sid} の飛行がありません（その作業区画は {have}）。番号を計画の SUBAREAS と照らし合わせるか、再開する計画の UAV 飛行経路を与えてください。</translation>
        </message>
        <message>
            <source>COMPLETED names sortie {sid}:{uav}, but {paths} has no sortie of UAV {uav} in sub-area {sid} (its UAVs there are {uavs}): check the UAV number (sub-area:UAV).</source>
            <translation>COMPLETED が飛行 {sid}:{uav} を挙げていますが、{paths} には作業区画 {sid} の UAV {uav} の飛行がありません（そこでの UAV は {uavs}）。UAV の番号（作業区画:UAV）を確かめてください。</translation>
        </message>
        <message>
            <source>Sortie {sid}:{uav} of {paths} has no trails in {trails}, so the ground it sprayed is unknown: give the TRAILS of the same plan.</source>
            <translation>{paths} の飛行 {sid}:{uav} の散布経路が {trails} にないので、散布した地面がわかりません。同じ計画の TRAILS を与えてください。</translation>
        </message>
        <message>
            <source>CAR_POSITION is on a piece of the road network that is not connected to the depot's ({d:,.0f} m from the nearest road the car can drive from the depot): join the pieces in ROADS, or move CAR_POSITION onto the road where the car stands.</source>
            <translation>CAR_POSITION はデポの道路網とつながっていない道路の上にあります（デポから車両が走れる最寄りの道路まで {d:,.0f} m）。ROADS で道路網をつなぐか、CAR_POSITION を車両がいる道路の上に移してください。</translation>
        </message>
        <message>
            <source>the depot (nothing completed)</source>
            <translation>デポ（済んだ飛行なし）</translation>
        </message>
        <message>
            <source>plan resumed</source>
            <translation>再開した計画</translation>
        </message>
        <message>
            <source>done: sub-areas whole</source>
            <translation>済み: 作業区画全体</translation>
        </message>
        <message>
            <source>done: single sorties</source>
            <translation>済み: 個々の飛行</translation>
        </message>
        <message>
            <source>ground sprayed (in today's fields)</source>
            <translation>散布済みの地面（現在の圃場内）</translation>
        </message>
        <message>
            <source>of it in SPRAYED</source>
            <translation>うち SPRAYED の分</translation>
        </message>
        <message>
            <source>ground left, planned here</source>
            <translation>残りの地面（ここで計画）</translation>
        </message>
        <message>
            <source>left unsprayed: narrower than one swath</source>
            <translation>散布せずに残す部分: 散布幅 1 本より狭い</translation>
        </message>
        <message>
            <source>sprayed twice: new swaths over sprayed ground</source>
            <translation>二重散布: 散布済みの地面にかかる新しい散布幅</translation>
        </message>
        <message>
            <source>fields added since the plan</source>
            <translation>計画のあとで追加された圃場</translation>
        </message>
        <message>
            <source>plan's ground no longer in the fields</source>
            <translation>もう圃場にない計画の地面</translation>
        </message>
        <message>
            <source>the car starts at</source>
            <translation>車両の出発地点</translation>
        </message>
        <message>
            <source>new sub-areas</source>
            <translation>新しい作業区画</translation>
        </message>
        <message>
            <source>mission time of the remainder</source>
            <translation>残りの作業時間</translation>
        </message>
        <message>
            <source>CAR_POSITION ({} m from the road)</source>
            <translation>CAR_POSITION（道路から {} m）</translation>
        </message>
        <message>
            <source>car position</source>
            <translation>車両の現在地</translation>
        </message>
        <message>
            <source>the landing stop of sortie {}, the last completed</source>
            <translation>最後に済んだ飛行 {} の着陸地点</translation>
        </message>
        <message>
            <source>{} sub-areas, {} sorties</source>
            <translation>作業区画 {}、飛行 {}</translation>
        </message>
        <message>
            <source>{} pieces, {}</source>
            <translation>{} か所、{}</translation>
        </message>
        <message>
            <source> (sub-areas {})</source>
            <translation>（作業区画 {}）</translation>
        </message>
        <message>
            <source>depot</source>
            <translation>デポ</translation>
        </message>
        <message>
            <source>Spraying mission plan</source>
            <translation>散布作業計画</translation>
        </message>
        <message>
            <source>Summary</source>
            <translation>概要</translation>
        </message>
        <message>
            <source> (no application rate: a tank lasts the spraying time)</source>
            <translation>（散布量の指定なし: 1 タンクで散布時間分）</translation>
        </message>
        <message>
            <source>Fleet and car</source>
            <translation>機体と車両</translation>
        </message>
        <message>
            <source>Sub-areas</source>
            <translation>作業区画</translation>
        </message>
        <message>
            <source>Flight time per sub-area (the paper's Table III)</source>
            <translation>作業区画ごとの飛行時間（論文の表 III）</translation>
        </message>
        <message>
            <source>Flight between trails: GA, then the access-point MIQP (the paper's Table II)</source>
            <translation>散布経路間の移動距離: GA の後、進入点 MIQP の後（論文の表 II）</translation>
        </message>
        <message>
            <source>The MIQP moves the access points (where a UAV enters and leaves a trail); it keeps a sortie's new points only where the flight gets shorter.</source>
            <translation>MIQP は進入点（UAV が散布経路に出入りする点）を動かします。飛行が短くなる場合にだけ、その飛行の新しい進入点を採用します。</translation>
        </message>
        <message>
            <source>Trail pattern: mitered offset (planned) vs zigzag (the paper's Table I)</source>
            <translation>散布経路のパターン: マイターオフセット（計画）とジグザグ（論文の表 I）</translation>
        </message>
        <message>
            <source>Zigzag: straight passes one swath apart at the angle with the fewest turns, over the same sub-areas.</source>
            <translation>ジグザグ: 同じ作業区画で、旋回が最も少ない角度に 1 散布幅間隔で引いた直線経路。</translation>
        </message>
        <message>
            <source>Sorties</source>
            <translation>飛行</translation>
        </message>
        <message>
            <source>Car legs</source>
            <translation>車両の区間</translation>
        </message>
        <message>
            <source>Plan checker</source>
            <translation>計画チェック</translation>
        </message>
        <message>
            <source>car</source>
            <translation>車両</translation>
        </message>
        <message>
            <source>car driving</source>
            <translation>車両の走行</translation>
        </message>
        <message>
            <source>car parked (sub-area colour)</source>
            <translation>車両の駐車（作業区画の色）</translation>
        </message>
        <message>
            <source>batteries and tanks serviced</source>
            <translation>バッテリー交換と薬剤補給</translation>
        </message>
        <message>
            <source>a sortie (sub-area colour)</source>
            <translation>飛行（作業区画の色）</translation>
        </message>
        <message>
            <source>figure</source>
            <translation>項目</translation>
        </message>
        <message>
            <source>value</source>
            <translation>値</translation>
        </message>
        <message>
            <source>parameter</source>
            <translation>パラメータ</translation>
        </message>
        <message>
            <source>Inputs</source>
            <translation>入力</translation>
        </message>
        <message>
            <source>sub-area</source>
            <translation>作業区画</translation>
        </message>
        <message>
            <source>visit</source>
            <translation>訪問順</translation>
        </message>
        <message>
            <source>area m²</source>
            <translation>面積 m²</translation>
        </message>
        <message>
            <source>trails</source>
            <translation>散布経路</translation>
        </message>
        <message>
            <source>sorties</source>
            <translation>飛行回数</translation>
        </message>
        <message>
            <source>flight min</source>
            <translation>飛行 分</translation>
        </message>
        <message>
            <source>worst UAV–car m</source>
            <translation>UAV–車両 最大距離 m</translation>
        </message>
        <message>
            <source>litres</source>
            <translation>薬剤 L</translation>
        </message>
        <message>
            <source>all</source>
            <translation>合計</translation>
        </message>
        <message>
            <source>offset</source>
            <translation>オフセット</translation>
        </message>
        <message>
            <source>zigzag</source>
            <translation>ジグザグ</translation>
        </message>
        <message>
            <source>UAV</source>
            <translation>UAV</translation>
        </message>
        <message>
            <source>length m</source>
            <translation>距離 m</translation>
        </message>
        <message>
            <source>spray m</source>
            <translation>散布 m</translation>
        </message>
        <message>
            <source>spray share</source>
            <translation>散布の割合</translation>
        </message>
        <message>
            <source>time min</source>
            <translation>時間 分</translation>
        </message>
        <message>
            <source>take-off min</source>
            <translation>離陸 分</translation>
        </message>
        <message>
            <source>landing min</source>
            <translation>着陸 分</translation>
        </message>
        <message>
            <source>tank used</source>
            <translation>タンク使用率</translation>
        </message>
        <message>
            <source>battery used</source>
            <translation>バッテリー使用率</translation>
        </message>
        <message>
            <source>leg</source>
            <translation>区間</translation>
        </message>
        <message>
            <source>from</source>
            <translation>出発</translation>
        </message>
        <message>
            <source>to</source>
            <translation>到着</translation>
        </message>
        <message>
            <source>start min</source>
            <translation>開始 分</translation>
        </message>
        <message>
            <source>end min</source>
            <translation>終了 分</translation>
        </message>
        <message>
            <source>check</source>
            <translation>チェック</translation>
        </message>
        <message>
            <source>result</source>
            <translation>結果</translation>
        </message>
        <message>
            <source>limit</source>
            <translation>制限</translation>
        </message>
        <message>
            <source>detail</source>
            <translation>詳細</translation>
        </message>
        <message>
            <source>sub-areas</source>
            <translation>作業区画数</translation>
        </message>
        <message>
            <source>mission time (car back at the depot)</source>
            <translation>作業時間（車両がデポに戻るまで）</translation>
        </message>
        <message>
            <source>lower bound: area/(K·w·v) + (n−1)·service</source>
            <translation>下限: 面積/(K·w·v) + (n−1)·補給時間</translation>
        </message>
        <message>
            <source>sprayable area</source>
            <translation>散布可能面積</translation>
        </message>
        <message>
            <source>sprayed share of the sprayable area</source>
            <translation>散布可能面積のうち散布した割合</translation>
        </message>
        <message>
            <source>UAV transit share of flight</source>
            <translation>飛行のうち移動の割合</translation>
        </message>
        <message>
            <source>car distance</source>
            <translation>車両の走行距離</translation>
        </message>
        <message>
            <source>planning time</source>
            <translation>計画時間</translation>
        </message>
        <message>
            <source> at {} L/ha = {} m</source>
            <translation>、{} L/ha で {} m</translation>
        </message>
        <message>
            <source>UAVs (K)</source>
            <translation>UAV 数 (K)</translation>
        </message>
        <message>
            <source>speed</source>
            <translation>速度</translation>
        </message>
        <message>
            <source>swath width</source>
            <translation>散布幅</translation>
        </message>
        <message>
            <source>spraying per tank</source>
            <translation>1 タンクの散布時間</translation>
        </message>
        <message>
            <source>tank</source>
            <translation>タンク</translation>
        </message>
        <message>
            <source>spray length per tank (the tighter binds)</source>
            <translation>1 タンクの散布距離（厳しい方を適用）</translation>
        </message>
        <message>
            <source>flight per battery (car legs included)</source>
            <translation>1 バッテリーの飛行（車両との往復を含む）</translation>
        </message>
        <message>
            <source>radio range UAV–car</source>
            <translation>UAV–車両の通信範囲</translation>
        </message>
        <message>
            <source>car speed</source>
            <translation>車両の速度</translation>
        </message>
        <message>
            <source>service per stop</source>
            <translation>停車ごとの補給時間</translation>
        </message>
        <message>
            <source>seed</source>
            <translation>乱数シード</translation>
        </message>
        <message>
            <source>input</source>
            <translation>入力</translation>
        </message>
        <message>
            <source>flight time (min)</source>
            <translation>飛行時間（分）</translation>
        </message>
        <message>
            <source>take-off (min since start)</source>
            <translation>離陸（開始からの分）</translation>
        </message>
        <message>
            <source>after the GA (m)</source>
            <translation>GA の後（m）</translation>
        </message>
        <message>
            <source>after the MIQP (m)</source>
            <translation>MIQP の後（m）</translation>
        </message>
        <message>
            <source>MIQP time (s)</source>
            <translation>MIQP の計算時間（秒）</translation>
        </message>
        <message>
            <source>trail length (m)</source>
            <translation>散布経路の長さ（m）</translation>
        </message>
        <message>
            <source>number of turns</source>
            <translation>旋回の数</translation>
        </message>
        <message>
            <source>total turning angle (π)</source>
            <translation>旋回角の合計（π）</translation>
        </message>
        <message>
            <source>Litres: {} L in all, in {} tank fills at the car (one per sortie, {} L tanks: {} tanks' worth{}).</source>
            <translation>薬剤: 合計 {} L、車両での補給 {} 回（飛行ごとに 1 回、{} L タンク: {} タンク分{}）。</translation>
        </message>
        <message>
            <source>; litres from the spraying time, no application rate set</source>
            <translation>。散布量の指定がないため、散布時間から算出</translation>
        </message>
        <message>
            <source>minutes since the start</source>
            <translation>開始からの時間（分）</translation>
        </message>
        <message>
            <source>UAV {}</source>
            <translation>UAV {}</translation>
        </message>
        <message>
            <source>The plan</source>
            <translation>計画</translation>
        </message>
        <message>
            <source>Timeline</source>
            <translation>タイムライン</translation>
        </message>
        <message>
            <source>all checks passed</source>
            <translation>すべてのチェックに合格</translation>
        </message>
        <message>
            <source>FAILED</source>
            <translation>不合格</translation>
        </message>
        <message>
            <source>Sub-area maps</source>
            <translation>作業区画ごとの地図</translation>
        </message>
        <message>
            <source>pass</source>
            <translation>合格</translation>
        </message>
        <message>
            <source>FAIL</source>
            <translation>不合格</translation>
        </message>
        <message>
            <source>Map</source>
            <translation>地図</translation>
        </message>
        <message>
            <source>Warnings</source>
            <translation>警告</translation>
        </message>
        <message>
            <source>, {} % kept in reserve</source>
            <translation>、{} % を予備として残す</translation>
        </message>
        <message>
            <source>status</source>
            <translation>状態</translation>
        </message>
        <message>
            <source>fields</source>
            <translation>圃場数</translation>
        </message>
        <message>
            <source>mission h</source>
            <translation>作業時間 (h)</translation>
        </message>
        <message>
            <source>coverage</source>
            <translation>カバレッジ</translation>
        </message>
        <message>
            <source>car km</source>
            <translation>車両 km</translation>
        </message>
        <message>
            <source>why not planned</source>
            <translation>計画できなかった理由</translation>
        </message>
        <message>
            <source>Farms</source>
            <translation>農場</translation>
        </message>
        <message>
            <source>planned</source>
            <translation>計画済み</translation>
        </message>
        <message>
            <source>failed</source>
            <translation>失敗</translation>
        </message>
        <message>
            <source>&amp;Coverage planner</source>
            <translation>散布計画ツール(&amp;C)</translation>
        </message>
        <message>
            <source>Install Python packages…</source>
            <translation>Python パッケージのインストール…</translation>
        </message>
        <message>
            <source>Coverage planning</source>
            <translation>散布計画</translation>
        </message>
        <message>
            <source>drone</source>
            <translation>ドローン</translation>
        </message>
        <message>
            <source>spraying</source>
            <translation>散布</translation>
        </message>
        <message>
            <source>agriculture</source>
            <translation>農業</translation>
        </message>
        <message>
            <source>farm</source>
            <translation>圃場</translation>
        </message>
        <message>
            <source>crop protection</source>
            <translation>防除</translation>
        </message>
        <message>
            <source>path planning</source>
            <translation>経路計画</translation>
        </message>
        <message>
            <source>fleet</source>
            <translation>複数機</translation>
        </message>
        <message>
            <source>Number of UAVs (K)</source>
            <translation>UAV の数 (K)</translation>
        </message>
        <message>
            <source>UAV speed (m/s)</source>
            <translation>UAV の速度 (m/s)</translation>
        </message>
        <message>
            <source>Swath width (m)</source>
            <translation>散布幅 (m)</translation>
        </message>
        <message>
            <source>Spraying time per tank (min)</source>
            <translation>1 タンクの散布時間 (分)</translation>
        </message>
        <message>
            <source>Flight time per battery, to and from the car included (min)</source>
            <translation>1 バッテリーの飛行時間、車両との往復を含む (分)</translation>
        </message>
        <message>
            <source>Radio range UAV-car (m)</source>
            <translation>UAV–車両の通信範囲 (m)</translation>
        </message>
        <message>
            <source>Tank volume (L)</source>
            <translation>タンク容量 (L)</translation>
        </message>
        <message>
            <source>Application rate (L/ha; 0 = off: a tank lasts the spraying time)</source>
            <translation>散布量 (L/ha。0 = 指定なし: 1 タンクで散布時間分)</translation>
        </message>
        <message>
            <source>Battery reserve never planned (% of the flight time)</source>
            <translation>計画に使わないバッテリー予備 (飛行時間の %)</translation>
        </message>
        <message>
            <source>UAV acceleration and braking (m/s²; 0 = constant speed, corners free)</source>
            <translation>UAVの加速度・減速度（m/s²、0 = 等速でコーナーの減速なし）</translation>
        </message>
        <message>
            <source>Clearance kept from the no-fly areas (m)</source>
            <translation>飛行禁止区域からの離隔距離（m）</translation>
        </message>
        <message>
            <source>Car speed (m/s)</source>
            <translation>車両の速度 (m/s)</translation>
        </message>
        <message>
            <source>Service time at the car per stop: batteries and tanks (min)</source>
            <translation>停車ごとの補給時間: バッテリーとタンク (分)</translation>
        </message>
        <message>
            <source>Partition GA: population</source>
            <translation>区画分割 GA: 個体数</translation>
        </message>
        <message>
            <source>Partition GA: iterations</source>
            <translation>区画分割 GA: 世代数</translation>
        </message>
        <message>
            <source>UAV plan GA (RKGA): population</source>
            <translation>UAV 計画 GA (RKGA): 個体数</translation>
        </message>
        <message>
            <source>UAV plan GA (RKGA): iterations</source>
            <translation>UAV 計画 GA (RKGA): 世代数</translation>
        </message>
        <message>
            <source>OR-Tools routing: safety time limit per solve (ms)</source>
            <translation>OR-Tools 経路探索: 1 回あたりの安全時間上限 (ms)</translation>
        </message>
        <message>
            <source>Access-point MIQP (SCIP): safety time limit per sub-area (s)</source>
            <translation>進入点 MIQP (SCIP): 作業区画あたりの安全時間上限 (秒)</translation>
        </message>
        <message>
            <source>Random seed (same inputs and seed give the same plan)</source>
            <translation>乱数シード (同じ入力とシードで同じ計画)</translation>
        </message>
        <message>
            <source>Install them from the menu Plugins &gt; Coverage planner &gt; Install Python packages…, or run: {}</source>
            <translation>メニューのプラグイン &gt; 散布計画ツール &gt; Python パッケージのインストール… からインストールするか、次を実行してください: {}</translation>
        </message>
        <message>
            <source>{} ('{}') is a {} layer; this needs a {} layer.</source>
            <translation>{}（'{}'）は {} レイヤです。{} レイヤが必要です。</translation>
        </message>
        <message>
            <source>This algorithm needs the Python package(s) {} which are not installed. {}</source>
            <translation>このアルゴリズムには Python パッケージ {} が必要ですが、インストールされていません。{}</translation>
        </message>
        <message>
            <source>{}: the layer could not be read.</source>
            <translation>{}: レイヤを読み込めませんでした。</translation>
        </message>
        <message>
            <source>{} ('{}') has no CRS: set it in Layer Properties &gt; Source (fields drawn in EPSG:4326 are fine) and run again.</source>
            <translation>{}（'{}'）に座標参照系がありません。レイヤプロパティ &gt; ソースで設定して（EPSG:4326 で描いた圃場で構いません）、もう一度実行してください。</translation>
        </message>
        <message>
            <source>{} ('{}') has the CRS '{}' (a GeoPackage written without one): its coordinates are read as that CRS. Set the layer's true CRS (Layer Properties &gt; Source) if the plan lands in the wrong place.</source>
            <translation>{}（'{}'）の座標参照系は '{}' です（座標参照系なしで書かれた GeoPackage）。座標はその座標参照系として読みます。計画の位置がずれる場合は、レイヤの正しい座標参照系を設定してください（レイヤプロパティ &gt; ソース）。</translation>
        </message>
        <message>
            <source>{} stopped on an internal error ({}: {}). Nothing was written. Please report it with the log (Processing &gt; History).</source>
            <translation>{} は内部エラーで停止しました（{}: {}）。何も書き出していません。ログ（プロセシング &gt; 履歴）を添えて報告してください。</translation>
        </message>
        <message>
            <source>{}: a feature could not be written ({}).</source>
            <translation>{}: 地物を書き込めませんでした（{}）。</translation>
        </message>
        <message>
            <source>Export the mission for ground stations (QGroundControl, Mission Planner, GPX, KML)</source>
            <translation>地上局用ミッションの書き出し (QGroundControl、Mission Planner、GPX、KML)</translation>
        </message>
        <message>
            <source>Spray altitude (m above the take-off point)</source>
            <translation>散布高度 (離陸地点からの m)</translation>
        </message>
        <message>
            <source>Transit altitude (m above the take-off point; empty: the spray altitude)</source>
            <translation>移動高度 (離陸地点からの m。空欄: 散布高度)</translation>
        </message>
        <message>
            <source>Geofence margin around the sub-area and its stops (m)</source>
            <translation>作業区画と停車位置の周りのジオフェンス余白 (m)</translation>
        </message>
        <message>
            <source>Ground-station files</source>
            <translation>地上局ファイル</translation>
        </message>
        <message>
            <source>UAV paths of a plan (planmission's UAV_PATHS, LineStringM)</source>
            <translation>計画の UAV 飛行経路 (planmission の UAV_PATHS、LineStringM)</translation>
        </message>
        <message>
            <source>Trails of the same plan (planmission's TRAILS)</source>
            <translation>同じ計画の散布経路 (planmission の TRAILS)</translation>
        </message>
        <message>
            <source>Car stops (planmission's STOPS): home, landing and rally points</source>
            <translation>車両の停車位置 (planmission の STOPS): ホーム、着陸地点、ラリーポイント</translation>
        </message>
        <message>
            <source>Car route (planmission's CAR_ROUTE), for GPX and KML</source>
            <translation>車両の経路 (planmission の CAR_ROUTE)、GPX と KML 用</translation>
        </message>
        <message>
            <source>No-fly areas (the plan's NO_FLY): exclusion polygons of the geofences</source>
            <translation>飛行禁止区域（計画のNO_FLY）：ジオフェンスの除外ポリゴン</translation>
        </message>
        <message>
            <source>Autopilot firmware</source>
            <translation>オートパイロットのファームウェア</translation>
        </message>
        <message>
            <source>Mission start (local time of this computer; empty: the next 06:00)</source>
            <translation>作業開始 (このコンピュータの現地時刻。空欄: 次の 06:00)</translation>
        </message>
        <message>
            <source>Replace another plan's mission files in the folder</source>
            <translation>フォルダ内の別の計画のミッションファイルを置き換える</translation>
        </message>
        <message>
            <source>Output folder</source>
            <translation>出力フォルダ</translation>
        </message>
        <message>
            <source>START_TIME ({}) is not a date and time: give e.g. 2026-12-18T06:00:00 (local time), or leave it empty for the next 06:00.</source>
            <translation>START_TIME（{}）は日時ではありません。例えば 2026-12-18T06:00:00（現地時刻）を指定するか、空欄にして次の 06:00 にしてください。</translation>
        </message>
        <message>
            <source>{} ('{}') is not a {} layer: give planmission's {} layer.</source>
            <translation>{}（'{}'）は {} レイヤではありません。planmission の {} レイヤを指定してください。</translation>
        </message>
        <message>
            <source>{} ('{}') lacks the field(s) {} of the planmission contract (it has: {}): give the {} layer planmission wrote.</source>
            <translation>{}（'{}'）には planmission の出力仕様の属性 {} がありません（ある属性: {}）。planmission が書き出した {} レイヤを指定してください。</translation>
        </message>
        <message>
            <source>{} ('{}') has no CRS: set the CRS planmission wrote it in.</source>
            <translation>{}（'{}'）に座標参照系がありません。planmission が書き出したときの座標参照系を設定してください。</translation>
        </message>
        <message>
            <source>UAV_PATHS ('{}') has no M values (seconds since mission start at every vertex): give the UAV_PATHS layer planmission wrote (a LineStringM; a copy saved as plain LineString loses the times).</source>
            <translation>UAV_PATHS（'{}'）に M 値（各頂点の作業開始からの秒）がありません。planmission が書き出した UAV_PATHS レイヤ（LineStringM）を指定してください（通常の LineString として保存したコピーでは時刻が失われます）。</translation>
        </message>
        <message>
            <source>{} sorties exported ({} firmware, spray {:g} m, transit {:g} m, cruise {:g} m/s); mission items per sortie {}–{}; mission start {}.</source>
            <translation>{} 回の飛行を書き出しました（{} ファームウェア、散布 {:g} m、移動 {:g} m、巡航 {:g} m/s）。飛行あたりのミッション項目 {}–{}、作業開始 {}。</translation>
        </message>
        <message>
            <source>{} has no single line geometry: give the UAV_PATHS planmission wrote (one line per sortie).</source>
            <translation>{} は単一のラインではありません。planmission が書き出した UAV_PATHS（飛行ごとに 1 本）を指定してください。</translation>
        </message>
        <message>
            <source>{} has no single line geometry.</source>
            <translation>{} は単一のラインではありません。</translation>
        </message>
        <message>
            <source>CAR_ROUTE ('{}') has no M values (seconds since mission start): give the CAR_ROUTE planmission wrote, or leave CAR_ROUTE empty.</source>
            <translation>CAR_ROUTE（'{}'）に M 値（作業開始からの秒）がありません。planmission が書き出した CAR_ROUTE を指定するか、CAR_ROUTE を空欄にしてください。</translation>
        </message>
        <message>
            <source>Farm attribute of the fields (one mission per farm; DEPOT and ROADS may carry it too)</source>
            <translation>圃場の農場属性（農場ごとに1ミッション。DEPOTとROADSにも同じ属性を付けられます）</translation>
        </message>
        <message>
            <source>every farm planned</source>
            <translation>すべての農場を計画しました</translation>
        </message>
        <message>
            <source>{} farms in FIELDS ('{}' by {}): {}.</source>
            <translation>FIELDS（'{1}'、{2} 別）に {0} 農場：{3}。</translation>
        </message>
        <message>
            <source>{} of {} farms planned{}; {} sub-areas, {} sorties in all.</source>
            <translation>{1} 農場のうち {0} 農場を計画しました{2}。サブエリア {3}、出撃 {4}（合計）。</translation>
        </message>
        <message>
            <source>Spraying plans: {} farms</source>
            <translation>散布計画：{} 農場</translation>
        </message>
        <message>
            <source>Spraying plans: {} farms ({})</source>
            <translation>散布計画：{} 農場（{}）</translation>
        </message>
        <message>
            <source>FARM_FIELD '{}' is not an attribute of FIELDS: pick the attribute that names each field's farm.</source>
            <translation>FARM_FIELD '{}' は FIELDS の属性ではありません。各圃場の農場を示す属性を選んでください。</translation>
        </message>
        <message>
            <source>FIELDS ('{}') has no features: add at least one field polygon.</source>
            <translation>FIELDS（'{}'）に地物がありません。圃場のポリゴンを 1 つ以上追加してください。</translation>
        </message>
        <message>
            <source>No farm could be planned, so nothing was written: {}</source>
            <translation>どの農場も計画できなかったため、何も書き出していません：{}</translation>
        </message>
        <message>
            <source>farm {} was not planned and is missing from every output: {}</source>
            <translation>農場 {} は計画できず、どの出力にも含まれていません：{}</translation>
        </message>
        <message>
            <source>{} farm(s) not planned: {}</source>
            <translation>計画できなかった農場 {} 件：{}</translation>
        </message>
        <message>
            <source>farm {}: ground-station files in {}</source>
            <translation>農場 {}：地上局ファイルは {} にあります</translation>
        </message>
        <message>
            <source>EXPORT_FOLDER ({}) holds a file named {}, where farm {}'s ground-station files go: move the file, or choose another folder.</source>
            <translation>EXPORT_FOLDER（{0}）に {1} という名前のファイルがあり、農場 {2} の地上局ファイルを置けません。そのファイルを移動するか、別のフォルダを選んでください。</translation>
        </message>
        <message>
            <source>Farm {}</source>
            <translation>農場 {}</translation>
        </message>
        <message>
            <source>Reading the layers</source>
            <translation>レイヤの読み込み</translation>
        </message>
        <message>
            <source>Preparing the farm and the road network</source>
            <translation>圃場と道路網の準備</translation>
        </message>
        <message>
            <source>Partitioning the farm into sub-areas</source>
            <translation>作業区画への分割</translation>
        </message>
        <message>
            <source>Planning the UAV sorties of each sub-area</source>
            <translation>作業区画ごとの UAV 飛行の計画</translation>
        </message>
        <message>
            <source>Choosing the car's stops and tour</source>
            <translation>車両の停車位置と巡回順の決定</translation>
        </message>
        <message>
            <source>Checking the plan</source>
            <translation>計画のチェック</translation>
        </message>
        <message>
            <source>Writing the outputs</source>
            <translation>出力の書き出し</translation>
        </message>
        <message>
            <source>Step {} of {}: {}</source>
            <translation>ステップ {}/{}: {}</translation>
        </message>
        <message>
            <source>offset (concentric loops)</source>
            <translation>オフセット (同心ループ)</translation>
        </message>
        <message>
            <source>zigzag (boustrophedon baseline)</source>
            <translation>ジグザグ (往復走行の比較用)</translation>
        </message>
        <message>
            <source>leave unsprayed (warn)</source>
            <translation>散布しない (警告)</translation>
        </message>
        <message>
            <source>spray a centre line (drift accepted)</source>
            <translation>中心線に沿って散布 (はみ出しを許容)</translation>
        </message>
        <message>
            <source>Generate spray trails</source>
            <translation>散布経路の生成</translation>
        </message>
        <message>
            <source>Trails</source>
            <translation>散布経路</translation>
        </message>
        <message>
            <source>Parts narrower than one swath</source>
            <translation>散布幅より狭い部分</translation>
        </message>
        <message>
            <source>Fields</source>
            <translation>圃場</translation>
        </message>
        <message>
            <source>No-spray obstacles</source>
            <translation>散布禁止区域</translation>
        </message>
        <message>
            <source>Pattern</source>
            <translation>経路パターン</translation>
        </message>
        <message>
            <source>{} trails, {:.0f} m, {} turns; coverage {:.4f} of the coverable area, overspray {:.4f}, sprayed share of the sprayable area {:.4f}.</source>
            <translation>散布経路 {} 本、{:.0f} m、旋回 {} 回。散布可能面積の被覆率 {:.4f}、区域外散布 {:.4f}、散布可能面積のうち散布した割合 {:.4f}。</translation>
        </message>
        <message>
            <source>SWATH_WIDTH is {} m: it must be greater than 0 (the DJI T16 sprays 6.5 m).</source>
            <translation>SWATH_WIDTH が {} m です。0 より大きくなければなりません（DJI T16 の散布幅は 6.5 m）。</translation>
        </message>
        <message>
            <source>FIELDS ('{}') has no features: add at least one field polygon (or untick 'Selected features only').</source>
            <translation>FIELDS（'{}'）に地物がありません。圃場のポリゴンを 1 つ以上追加してください（または「選択した地物のみ」のチェックを外してください）。</translation>
        </message>
        <message>
            <source>{:,.0f} m² narrower than one swath is left unsprayed: set '{}' to '{}' ({}) to spray it along a centre line, accepting drift beyond the edges.</source>
            <translation>散布幅より狭い {:,.0f} m² が散布されずに残ります。中心線に沿って散布するには「{}」を「{}」({}) にしてください（縁からのはみ出しを許容します）。</translation>
        </message>
        <message>
            <source>yes</source>
            <translation>はい</translation>
        </message>
        <message>
            <source>no</source>
            <translation>いいえ</translation>
        </message>
        <message>
            <source>(optional)</source>
            <translation>(省略可)</translation>
        </message>
        <message>
            <source>[advanced]</source>
            <translation>[詳細]</translation>
        </message>
        <message>
            <source>Parameter</source>
            <translation>パラメータ</translation>
        </message>
        <message>
            <source>Name</source>
            <translation>名前</translation>
        </message>
        <message>
            <source>Default</source>
            <translation>既定値</translation>
        </message>
        <message>
            <source>Range</source>
            <translation>範囲</translation>
        </message>
        <message>
            <source>Parameters and defaults</source>
            <translation>パラメータと既定値</translation>
        </message>
        <message>
            <source>Reference</source>
            <translation>参考文献</translation>
        </message>
        <message>
            <source>Outputs</source>
            <translation>出力</translation>
        </message>
        <message>
            <source>Coverage planner</source>
            <translation>散布計画ツール</translation>
        </message>
        <message>
            <source>Install</source>
            <translation>インストール</translation>
        </message>
        <message>
            <source>Installing Python packages for the coverage planner</source>
            <translation>散布計画ツール用の Python パッケージをインストール中</translation>
        </message>
        <message>
            <source>Every Python package the planner needs is installed.</source>
            <translation>計画に必要な Python パッケージはすべてインストール済みです。</translation>
        </message>
        <message>
            <source>The planner needs the Python packages {}, which QGIS's Python does not have. Install them for this QGIS profile (pinned versions, about 200 MB)?</source>
            <translation>計画には Python パッケージ {} が必要ですが、QGIS の Python にはありません。この QGIS プロファイルにインストールしますか（固定バージョン、約 200 MB）？</translation>
        </message>
        <message>
            <source>Installing {} in the background (see the task bar)…</source>
            <translation>{} をバックグラウンドでインストールしています（タスクバーを参照）…</translation>
        </message>
        <message>
            <source>still missing: {}</source>
            <translation>まだ足りません: {}</translation>
        </message>
        <message>
            <source>The packages could not be installed (no network, or no write access to the profile?). pip said: {} — install them yourself with: {}</source>
            <translation>パッケージをインストールできませんでした（ネットワークがない、またはプロファイルに書き込めない？）。pip の出力: {} — 次のコマンドで自分でインストールしてください: {}</translation>
        </message>
        <message>
            <source>The Python packages are installed in {}.</source>
            <translation>Python パッケージを {} にインストールしました。</translation>
        </message>
        <message>
            <source>UAV paths</source>
            <translation>UAV 飛行経路</translation>
        </message>
        <message>
            <source>Car route</source>
            <translation>車両の経路</translation>
        </message>
        <message>
            <source>Car stops</source>
            <translation>車両の停車位置</translation>
        </message>
        <message>
            <source>Sub-areas, fleet and car</source>
            <translation>作業区画、機体と車両</translation>
        </message>
        <message>
            <source>Car legs and plan checker</source>
            <translation>車両の区間と計画チェック</translation>
        </message>
        <message>
            <source>Legend</source>
            <translation>凡例</translation>
        </message>
        <message>
            <source>Its sorties</source>
            <translation>この区画の飛行</translation>
        </message>
        <message>
            <source>The whole plan: {} sub-areas in visit order, {} sorties</source>
            <translation>計画全体: 訪問順の作業区画 {}、飛行 {} 回</translation>
        </message>
        <message>
            <source>Sub-area {} (visit {} of {})</source>
            <translation>作業区画 {}（訪問 {}/{}）</translation>
        </message>
        <message>
            <source>{} sorties; its trails and UAV paths, the car's stops</source>
            <translation>飛行 {} 回。散布経路、UAV 飛行経路、車両の停車位置</translation>
        </message>
        <message>
            <source>Worker processes (0 = every core; 1 = plan in this process)</source>
            <translation>ワーカープロセス数（0 = 全コア、1 = このプロセスで計画）</translation>
        </message>
        <message>
            <source>Engine (local: processes on this computer; dask: a Dask cluster)</source>
            <translation>エンジン（local：このコンピューターのプロセス、dask：Dask クラスター）</translation>
        </message>
        <message>
            <source>Dask scheduler address, e.g. tcp://host:8786 (empty: a LocalCluster here)</source>
            <translation>Dask スケジューラーのアドレス（例：tcp://host:8786、空欄：このコンピューターの LocalCluster）</translation>
        </message>
        <message>
            <source>ENGINE=dask needs the Python packages dask and distributed, which are not installed: {} Or set ENGINE to local.</source>
            <translation>ENGINE=dask には Python パッケージ dask と distributed が必要ですが、インストールされていません：{} または ENGINE を local にしてください。</translation>
        </message>
        <message>
            <source>DASK_SCHEDULER is given ({}) but ENGINE is {}: set ENGINE to dask to use the cluster, or clear DASK_SCHEDULER.</source>
            <translation>DASK_SCHEDULER が指定されています（{}）が ENGINE は {} です。クラスターを使うには ENGINE を dask に、使わないなら DASK_SCHEDULER を空にしてください。</translation>
        </message>
        <message>
            <source>Partition the farm into sub-areas</source>
            <translation>作業区画への分割</translation>
        </message>
        <message>
            <source>Fitness weight W1: area balance (equation 1)</source>
            <translation>適応度の重み W1: 面積の均等 (式 1)</translation>
        </message>
        <message>
            <source>Fitness weight W2: perimeter balance (equation 1)</source>
            <translation>適応度の重み W2: 周長の均等 (式 1)</translation>
        </message>
        <message>
            <source>Fitness weight W3: compactness, largest perimeter (equation 1)</source>
            <translation>適応度の重み W3: まとまり、最大周長 (式 1)</translation>
        </message>
        <message>
            <source>No ROADS: the car may park anywhere; each sub-area's stop is the centre of its smallest enclosing circle.</source>
            <translation>ROADS がありません。車両はどこにでも駐車でき、各作業区画の停車位置は最小包含円の中心です。</translation>
        </message>
        <message>
            <source>{} sub-areas (the paper's count {}, the search started from {}), {:,.0f} m² in {} cluster(s); partitioned in {:.1f} s.</source>
            <translation>作業区画 {}（論文の数 {}、探索開始 {}）、{:,.0f} m²、クラスタ {}。分割に {:.1f} 秒。</translation>
        </message>
        <message>
            <source>Plan the whole mission</source>
            <translation>作業全体の計画</translation>
        </message>
        <message>
            <source>Road classes the car may drive (comma-separated; empty: OSM's drivable classes)</source>
            <translation>車両が走行できる道路種別 (カンマ区切り。空欄: OSM の走行可能な種別)</translation>
        </message>
        <message>
            <source>No-fly areas (buildings, woods, power lines: flown round at the clearance, not sprayed)</source>
            <translation>飛行禁止区域（建物、森林、送電線：離隔距離を保って迂回し、散布しない）</translation>
        </message>
        <message>
            <source>Roads (e.g. OSM lines with a highway attribute)</source>
            <translation>道路 (例: highway 属性のある OSM のライン)</translation>
        </message>
        <message>
            <source>Road class attribute</source>
            <translation>道路種別の属性</translation>
        </message>
        <message>
            <source>Depot (car start and end; default: the road nearest the farm's centre)</source>
            <translation>デポ (車両の出発と帰着。既定: 圃場の中心に最も近い道路)</translation>
        </message>
        <message>
            <source>Report</source>
            <translation>報告書</translation>
        </message>
        <message>
            <source>HTML files (*.html)</source>
            <translation>HTML ファイル (*.html)</translation>
        </message>
        <message>
            <source>PDF report</source>
            <translation>PDF 報告書</translation>
        </message>
        <message>
            <source>PDF files (*.pdf)</source>
            <translation>PDF ファイル (*.pdf)</translation>
        </message>
        <message>
            <source>DEPOT ('{}') has no point: add the yard where the car starts, or leave DEPOT empty.</source>
            <translation>DEPOT（'{}'）に点がありません。車両が出発する場所を追加するか、DEPOT を空欄にしてください。</translation>
        </message>
        <message>
            <source>DEPOT has {} points; the first is used.</source>
            <translation>DEPOT に点が {} 個あります。最初の点を使います。</translation>
        </message>
        <message>
            <source>ROADS ('{}') has no features: load the farm's road layer (e.g. OSM lines) or draw the farm tracks.</source>
            <translation>ROADS（'{}'）に地物がありません。圃場の道路レイヤ（例: OSM のライン）を読み込むか、農道を描いてください。</translation>
        </message>
        <message>
            <source>{} sub-areas, {} sorties; mission {:.2f} h (lower bound {:.2f} h); coverage {:.4f}; transit share {:.3f}; planned in {:.1f} s; plan checker: all checks passed.</source>
            <translation>作業区画 {}、飛行 {} 回。作業時間 {:.2f} 時間（下限 {:.2f} 時間）、被覆率 {:.4f}、移動の割合 {:.3f}、計画 {:.1f} 秒。計画チェック: すべて合格。</translation>
        </message>
        <message>
            <source>{} must be greater than 0 (got {}).</source>
            <translation>{} は 0 より大きくなければなりません（入力値: {}）。</translation>
        </message>
        <message>
            <source>Plan the UAV paths of each sub-area</source>
            <translation>作業区画ごとの UAV 飛行経路の計画</translation>
        </message>
        <message>
            <source>Sub-areas (partitionfarm's, or polygons you drew)</source>
            <translation>作業区画 (partitionfarm の出力、または描いたポリゴン)</translation>
        </message>
        <message>
            <source>Car stops (subarea_id, kind; e.g. partitionfarm's)</source>
            <translation>車両の停車位置 (subarea_id、kind。例: partitionfarm の出力)</translation>
        </message>
        <message>
            <source>SUBAREAS has no subarea_id field: the feature ids number the sub-areas.</source>
            <translation>SUBAREAS に subarea_id 属性がありません。地物 ID を作業区画の番号にします。</translation>
        </message>
        <message>
            <source>{} sub-areas, {} trails, {} sorties; longest sortie {:,.0f} m (one battery flies {:,.0f} m); transit share {:.3f}; farthest UAV from the car {:,.0f} m (radio range {:,.0f} m); planned in {:.1f} s.</source>
            <translation>作業区画 {}、散布経路 {} 本、飛行 {} 回。最長の飛行 {:,.0f} m（1 バッテリーで {:,.0f} m）、移動の割合 {:.3f}、車両から最も遠い UAV {:,.0f} m（通信範囲 {:,.0f} m）、計画 {:.1f} 秒。</translation>
        </message>
        <message>
            <source>SUBAREAS ('{}') has no features: run partitionfarm first, or draw the sub-areas.</source>
            <translation>SUBAREAS（'{}'）に地物がありません。先に partitionfarm を実行するか、作業区画を描いてください。</translation>
        </message>
        <message>
            <source>Coverage mission (stage by stage)</source>
            <translation>散布作業 (段階ごと)</translation>
        </message>
        <message>
            <source>Coverage planner {}</source>
            <translation>散布計画ツール {}</translation>
        </message>
        <message>
            <source>Replan the rest of a mission</source>
            <translation>残りの作業の再計画</translation>
        </message>
        <message>
            <source>replan</source>
            <translation>再計画</translation>
        </message>
        <message>
            <source>resume</source>
            <translation>再開</translation>
        </message>
        <message>
            <source>interrupted</source>
            <translation>中断</translation>
        </message>
        <message>
            <source>remaining</source>
            <translation>残り</translation>
        </message>
        <message>
            <source>as-applied</source>
            <translation>散布実績</translation>
        </message>
        <message>
            <source>Sub-areas left</source>
            <translation>残りの作業区画</translation>
        </message>
        <message>
            <source>Trails left</source>
            <translation>残りの散布経路</translation>
        </message>
        <message>
            <source>UAV paths left</source>
            <translation>残りの UAV 飛行経路</translation>
        </message>
        <message>
            <source>Car route left</source>
            <translation>残りの車両経路</translation>
        </message>
        <message>
            <source>Car stops left</source>
            <translation>残りの停車位置</translation>
        </message>
        <message>
            <source>Fields as they are now</source>
            <translation>現在の圃場</translation>
        </message>
        <message>
            <source>Depot (where the car ends; default: the road nearest the farm's centre)</source>
            <translation>デポ (車両の帰着地点。既定: 圃場の中心に最も近い道路)</translation>
        </message>
        <message>
            <source>Trails of the plan being resumed (its TRAILS)</source>
            <translation>再開する計画の散布経路 (その TRAILS)</translation>
        </message>
        <message>
            <source>UAV paths of the plan being resumed (its UAV_PATHS)</source>
            <translation>再開する計画の UAV 飛行経路 (その UAV_PATHS)</translation>
        </message>
        <message>
            <source>Completed: sub-areas done whole and sub-area:UAV sorties, e.g. 1,2,3,4:1,4:2</source>
            <translation>済んだ作業: 全部済んだ作業区画と 作業区画:UAV の飛行。例: 1,2,3,4:1,4:2</translation>
        </message>
        <message>
            <source>Ground already sprayed (e.g. an as-applied map)</source>
            <translation>散布済みの地面 (例: 散布実績図)</translation>
        </message>
        <message>
            <source>Where the car is now (default: the landing stop of the last completed sortie)</source>
            <translation>車両の現在地 (既定: 最後に済んだ飛行の着陸地点)</translation>
        </message>
        <message>
            <source>Report of the rest</source>
            <translation>残りの報告書</translation>
        </message>
        <message>
            <source>PDF report of the rest</source>
            <translation>残りの PDF 報告書</translation>
        </message>
        <message>
            <source>Spraying mission: the rest after an interruption</source>
            <translation>散布作業: 中断後の残り</translation>
        </message>
        <message>
            <source>Done {:.2f} ha, left {:.2f} ha: {} new sub-areas, {} sorties; the rest takes {:.2f} h (lower bound {:.2f} h) from the restart; coverage {:.4f}; {:.1f} m² sprayed twice; planned in {:.1f} s; plan checker: all checks passed.</source>
            <translation>済み {:.2f} ha、残り {:.2f} ha: 新しい作業区画 {}、飛行 {}。残りは再開から {:.2f} 時間（下限 {:.2f} 時間）。被覆率 {:.4f}。二重散布 {:.1f} m²。計画時間 {:.1f} 秒。計画チェック: すべて合格。</translation>
        </message>
        <message>
            <source>{} ('{}') has no field {}: give the {} layer that planmission (or replanremaining) wrote for the plan being resumed, with its fields as written.</source>
            <translation>{}（'{}'）に属性 {} がありません。再開する計画で planmission（または replanremaining）が書き出した {} レイヤを、属性をそのままにして与えてください。</translation>
        </message>
        <message>
            <source>CAR_POSITION ('{}') has no point in the FIELDS CRS: add the point where the car stands (check the layer's CRS), or leave CAR_POSITION empty.</source>
            <translation>CAR_POSITION（'{}'）に FIELDS の座標参照系での点がありません。車両がいる場所の点を追加するか（レイヤの座標参照系を確かめてください）、CAR_POSITION を空にしてください。</translation>
        </message>
        <message>
            <source>CAR_POSITION has {} points; the first is used.</source>
            <translation>CAR_POSITION に点が {} 個あります。最初の点を使います。</translation>
        </message>
        <message>
            <source>Route the car (stops, tour, mission timeline)</source>
            <translation>車両経路の計画 (停車位置、巡回、タイムライン)</translation>
        </message>
        <message>
            <source>Timed UAV paths</source>
            <translation>時刻付き UAV 飛行経路</translation>
        </message>
        <message>
            <source>Trails (planuavpaths' TRAILS)</source>
            <translation>散布経路 (planuavpaths の TRAILS)</translation>
        </message>
        <message>
            <source>UAV paths (planuavpaths' UAV_PATHS)</source>
            <translation>UAV 飛行経路 (planuavpaths の UAV_PATHS)</translation>
        </message>
        <message>
            <source>Depot (car start and end; default: the road nearest the sub-areas' centre)</source>
            <translation>デポ (車両の出発と帰着。既定: 作業区画の中心に最も近い道路)</translation>
        </message>
        <message>
            <source>{} sub-areas in the order {}; mission {:.2f} h (lower bound {:.2f} h); car {:.2f} km; worst UAV-car distance {:,.0f} m (radio range {:,.0f} m); planned in {:.1f} s; checks passed.</source>
            <translation>作業区画 {}、訪問順 {}。作業時間 {:.2f} 時間（下限 {:.2f} 時間）、車両 {:.2f} km、UAV–車両の最大距離 {:,.0f} m（通信範囲 {:,.0f} m）、計画 {:.1f} 秒。チェック合格。</translation>
        </message>
        <message>
            <source>UAV_PATHS ('{}') has no features: run planuavpaths first.</source>
            <translation>UAV_PATHS（'{}'）に地物がありません。先に planuavpaths を実行してください。</translation>
        </message>
        <message>
            <source>TRAILS ('{}') has no features: run planuavpaths first.</source>
            <translation>TRAILS（'{}'）に地物がありません。先に planuavpaths を実行してください。</translation>
        </message>
        <message>
            <source>The style file {} is missing from the plugin: {} keeps QGIS's default look.</source>
            <translation>スタイルファイル {} がプラグインにありません。{} は QGIS の既定の表示のままです。</translation>
        </message>
    </context>
</TS>
