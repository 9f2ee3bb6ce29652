<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="ja_JP">
    <context>
        <name>CoveragePlanner</name>
        <message>
            <source>no better access points than the input's (SCIP: {status})</source>
            <translation>入力の進入点より良い進入点がありません（SCIP: {status}）</translation>
        </message>
        <message>
            <source>kept the GA plan: the refined plan failed its check ({problems})</source>
            <translation>GA の計画を維持: 改良した計画がチェックに通りませんでした（{problems}）</translation>
        </message>
        <message>
            <source>sub-area {sid}: the plan has no sorties to refine.</source>
            <translation>作業区画 {sid}: 計画に改良する飛行がありません。</translation>
        </message>
        <message>
            <source>start must be 'dp' or 'input' (got {value!r}).</source>
            <translation>start は 'dp' か 'input' でなければなりません（入力値: {value!r}）。</translation>
        </message>
        <message>
            <source>MIQP settings: need time_limit_s &gt; 0, node_limit &gt;= 1, mip_gap &gt;= 0, abs_gap &gt;= 0, start_spacing &gt; 0 and prune_rounds &gt;= 0.</source>
            <translation>MIQP の設定: time_limit_s &gt; 0、node_limit &gt;= 1、mip_gap &gt;= 0、abs_gap &gt;= 0、start_spacing &gt; 0、prune_rounds &gt;= 0 が必要です。</translation>
        </message>
        <message>
            <source>objective must be 'squared' or 'euclidean' (got {value!r}).</source>
            <translation>objective は 'squared' か 'euclidean' でなければなりません（入力値: {value!r}）。</translation>
        </message>
        <message>
            <source>the NO_FLY areas close a hop between the new access points</source>
            <translation>新しいアクセス点の間の移動が飛行禁止区域でふさがれます</translation>
        </message>
        <message>
            <source>the new access points break a limit: {problems}</source>
            <translation>新しい進入点は制限を超えます: {problems}</translation>
        </message>
        <message>
            <source>new access points on {kept} of {n} sorties: total flight {change}</source>
            <translation>{n} 回の飛行のうち {kept} 回で新しい進入点を採用: 総飛行 {change}</translation>
        </message>
        <message>
            <source>UAV {uav}: {reason}</source>
            <translation>UAV {uav}: {reason}</translation>
        </message>
        <message>
            <source>kept the GA plan: no sortie got shorter ({reasons})</source>
            <translation>GA の計画を維持: 短くなった飛行がありません（{reasons}）</translation>
        </message>
        <message>
            <source>kept the GA plan: no sortie got shorter</source>
            <translation>GA の計画を維持: 短くなった飛行がありません</translation>
        </message>
        <message>
            <source>SCIP stopped on its {cap:g} s safety cap for UAV {uavs} (the machine is slow or busy): these access points may differ from run to run</source>
            <translation>UAV {uavs} で SCIP が安全上限の {cap:g} 秒で停止しました（計算機が遅いか混んでいます）: この進入点は実行ごとに変わることがあります</translation>
        </message>
        <message>
            <source>sub-area {sid}: the plan flies trail {trail}, which is not given.</source>
            <translation>作業区画 {sid}: 計画が散布経路 {trail} を飛びますが、その経路は与えられていません。</translation>
        </message>
        <message>
            <source>the real flight would not get shorter ({new} vs {old}): the squared-distance objective is only a proxy</source>
            <translation>実際の飛行は短くなりません（{new} と {old}）: 距離の二乗の目的関数は近似にすぎません</translation>
        </message>
        <message>
            <source>the real flight would not get quicker ({new} vs {old}): the squared-distance objective is only a proxy</source>
            <translation>実際の飛行は速くなりません（{new} と {old}）: 距離の二乗の目的関数は近似にすぎません</translation>
        </message>
        <message>
            <source>the new sortie fails its check: {problems}</source>
            <translation>新しい飛行はチェックに通りません: {problems}</translation>
        </message>
        <message>
            <source>UAV {uav} kept its GA access points: {reason}</source>
            <translation>UAV {uav} は GA の進入点を維持: {reason}</translation>
        </message>
        <message>
            <source>sub-area {sid}: there are no trails to plan (is the sub-area empty?).</source>
            <translation>作業区画 {sid}: 計画する散布経路がありません（作業区画が空ではありませんか）。</translation>
        </message>
        <message>
            <source>sub-area {sid}: two trails share an id; trail ids must be unique.</source>
            <translation>作業区画 {sid}: 2 本の散布経路が同じ ID です。散布経路の ID は一意でなければなりません。</translation>
        </message>
        <message>
            <source>sub-area {sid}: its trails need {need:,.2f} km of spraying but {k} UAVs spray {cap:,.2f} km in one battery cycle (one tank each); make the sub-area smaller or add UAVs.</source>
            <translation>作業区画 {sid}: 散布経路には {need:,.2f} km の散布が必要ですが、{k} 機の UAV が 1 バッテリーサイクル（各 1 タンク）で散布できるのは {cap:,.2f} km です。作業区画を小さくするか、UAV を増やしてください。</translation>
        </message>
        <message>
            <source>sub-area {sid}: the assignment failed its check: {problems}</source>
            <translation>作業区画 {sid}: 割り当てがチェックに通りません: {problems}</translation>
        </message>
        <message>
            <source>sub-area {sid}: {capped} of {solves} routing solves stopped on their time limit (the machine is slow or busy), so this plan may differ from run to run; raise the solve time limit to make it repeatable</source>
            <translation>作業区画 {sid}: {solves} 回の経路計算のうち {capped} 回が時間制限で停止しました（計算機が遅いか混んでいます）。この計画は実行ごとに変わることがあります。再現させるには計算の時間制限を上げてください</translation>
        </message>
        <message>
            <source>sub-area {sid}: {idle} of {k} UAVs have nothing to fly and stay on the car</source>
            <translation>作業区画 {sid}: {k} 機中 {idle} 機の UAV は飛ぶものがなく車両に残ります</translation>
        </message>
        <message>
            <source>GA settings: need population &gt;= 2 and 1 &lt;= elites &lt; population (got {population}, {elites}).</source>
            <translation>GA の設定: population &gt;= 2 かつ 1 &lt;= elites &lt; population が必要です（入力値: {population}、{elites}）。</translation>
        </message>
        <message>
            <source>GA settings: crossover_rate and mutation_rate must be in [0, 1].</source>
            <translation>GA の設定: crossover_rate と mutation_rate は [0, 1] の範囲でなければなりません。</translation>
        </message>
        <message>
            <source>sub-area {sid}: no assignment of its {n} trails{left} ({need:,.2f} km of spraying) to {k} UAVs keeps every sortie within one tank ({tank:,.0f} m) and one battery ({battery:,.0f} m, car legs included); make the sub-area smaller or move the car closer.</source>
            <translation>作業区画 {sid}: {n} 本の散布経路{left}（散布 {need:,.2f} km）を {k} 機の UAV に割り当てて、どの飛行も 1 タンク（{tank:,.0f} m）と 1 バッテリー（{battery:,.0f} m、車両との往復を含む）に収める方法がありません。作業区画を小さくするか、車両を近づけてください。</translation>
        </message>
        <message>
            <source>sub-area {sid}: trail {trail} is {length:,.2f} km long but one tank sprays {tank:,.2f} km; split it into arcs first (split_long_trails).</source>
            <translation>作業区画 {sid}: 散布経路 {trail} は {length:,.2f} km ありますが、1 タンクで散布できるのは {tank:,.2f} km です。先に弧に分割してください（split_long_trails）。</translation>
        </message>
        <message>
            <source>sub-area {sid}: trail {trail} ({length:,.0f} m) is too far from the car: a sortie flying only it is about {sortie:,.0f} m but one battery flies {battery:,.0f} m; move the take-off/landing point closer.</source>
            <translation>作業区画 {sid}: 散布経路 {trail}（{length:,.0f} m）は車両から遠すぎます。この経路だけを飛ぶ飛行でも約 {sortie:,.0f} m ですが、1 バッテリーで飛べるのは {battery:,.0f} m です。離着陸地点を近づけてください。</translation>
        </message>
        <message>
            <source>the GA found nothing better than the greedy baseline</source>
            <translation>GA は貪欲法の基準解より良い解を見つけられませんでした</translation>
        </message>
        <message>
            <source> (the best found leaves {missing} out)</source>
            <translation>（見つかった最良の解でも {missing} 本が残ります）</translation>
        </message>
        <message>
            <source>sub-area {sid}: {where}, beyond the {radius:,.0f} m radio range. Add the farm track that serves it to ROADS, or raise COMM_RADIUS if your radios reach farther.</source>
            <translation>作業区画 {sid}: {where}。{radius:,.0f} m の通信範囲の外です。この区画に通じる農道を ROADS に加えるか、無線がもっと届くなら COMM_RADIUS を上げてください。</translation>
        </message>
        <message>
            <source>sub-area {sid}: no road stops keep every UAV within the {radius:,.0f} m radio range: {m} parking spot{spots} within range of the sub-area (nearest {d:,.0f} m away), {checks} pair{pairs} checked{closest}. Re-plan the sub-area smaller, add roads to ROADS, or raise COMM_RADIUS if your radios reach farther.</source>
            <translation>作業区画 {sid}: どの道路上の停車地点の組でも、すべての UAV を {radius:,.0f} m の通信範囲内に保てません。作業区画の範囲内の駐車候補 {m} 箇所（最寄り {d:,.0f} m）、{checks} 組を確認{closest}。作業区画を小さく計画し直すか、ROADS に道路を加えるか、無線がもっと届くなら COMM_RADIUS を上げてください。</translation>
        </message>
        <message>
            <source>radio_margin must be at least 0 m and less than COMM_RADIUS ({radius:g} m); got {value!r}.</source>
            <translation>radio_margin は 0 m 以上で COMM_RADIUS（{radius:g} m）未満でなければなりません（入力値: {value!r}）。</translation>
        </message>
        <message>
            <source>sub-area {sid}: no sortie flies anything, so there is nothing to stop for.</source>
            <translation>作業区画 {sid}: 何かを飛ぶ飛行がないため、停車する理由がありません。</translation>
        </message>
        <message>
            <source>no road the car may park on</source>
            <translation>車両が駐車できる道路がありません</translation>
        </message>
        <message>
            <source>the nearest road the car may park on is {d:,.0f} m from where the UAVs fly</source>
            <translation>車両が駐車できる最寄りの道路は UAV が飛ぶ場所から {d:,.0f} m です</translation>
        </message>
        <message>
            <source>; the closest pair leaves a UAV {d:,.0f} m from the car</source>
            <translation>。最も近い組でも UAV が車両から {d:,.0f} m 離れます</translation>
        </message>
        <message>
            <source>; no pair lets every battery last (the car legs make a sortie longer than {battery:,.0f} m) or lets the car reach the landing stop before the first landing</source>
            <translation>。どの組でも、すべてのバッテリーが持たないか（車両との往復で飛行が {battery:,.0f} m を超えます）、最初の着陸までに車両が着陸地点に着けません</translation>
        </message>
        <message>
            <source>The car cannot reach every sub-area from the depot: {which} (the depot's network is {km:.1f} km). Join the pieces in ROADS (a missing link, or tracks drawn without a shared vertex: snap them or node the layer at crossings), or move the depot.</source>
            <translation>車両がデポからすべての作業区画に行けません: {which}（デポの道路網は {km:.1f} km）。ROADS の途切れをつないでください（欠けた道路、または頂点を共有せずに描いた道路: スナップするか、交差点でレイヤにノードを作ってください）。またはデポを移してください。</translation>
        </message>
        <message>
            <source>OR-Tools found no car tour ({status}).</source>
            <translation>OR-Tools が車両の巡回経路を見つけられませんでした（{status}）。</translation>
        </message>
        <message>
            <source>sub-area {sid}, UAV {uav}: the sortie sprays {spray:,.0f} m but one tank sprays {tank:,.0f} m, wherever the car stops: re-plan the sub-area.</source>
            <translation>作業区画 {sid}、UAV {uav}: この飛行は {spray:,.0f} m 散布しますが、1 タンクで散布できるのは {tank:,.0f} m です。車両がどこに停まっても同じです。作業区画を計画し直してください。</translation>
        </message>
        <message>
            <source>The car cannot drive from where it starts to where the tour ends: the two are on pieces of the road network that are not connected. Join the pieces in ROADS.</source>
            <translation>車両が出発する場所から巡回の終わる場所まで走れません: 両者はつながっていない道路網の別々の部分にあります。ROADS の途切れをつないでください。</translation>
        </message>
        <message>
            <source>sub-area {sid}: its roads ({km:.1f} km, nearest {d:,.0f} m away) are not connected to the depot's road network</source>
            <translation>作業区画 {sid}: その道路（{km:.1f} km、最寄り {d:,.0f} m）はデポの道路網とつながっていません</translation>
        </message>
        <message>
            <source>sub-area {sid}: the partition's car stop is {d:,.0f} m from the nearest place the car may park on the depot's roads; that place was checked instead.</source>
            <translation>作業区画 {sid}: 分割で決めた車両の停車地点は、デポの道路上で車両が駐車できる最寄りの場所から {d:,.0f} m 離れています。代わりにその場所を確認しました。</translation>
        </message>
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
            <source>{n} path(s)</source>
            <translation>{n} 経路</translation>
        </message>
        <message>
            <source>0 within {keep:g} m</source>
            <translation>{keep:g} m 以内は 0</translation>
        </message>
        <message>
            <source>{n} stop(s)</source>
            <translation>{n} 地点</translation>
        </message>
        <message>
            <source>{n} trail(s) flown by no UAV (e.g. trail {trail})</source>
            <translation>どの UAV も飛ばない散布経路が {n} 本（例: 散布経路 {trail}）</translation>
        </message>
        <message>
            <source>sorties fly trails that are not in the plan: {ids}</source>
            <translation>計画にない散布経路を飛ぶ飛行があります: {ids}</translation>
        </message>
        <message>
            <source>{n} problem(s)</source>
            <translation>{n} 件の問題</translation>
        </message>
        <message>
            <source>≤ {m:,.0f} m (one tank)</source>
            <translation>≤ {m:,.0f} m（1 タンク）</translation>
        </message>
        <message>
            <source>{n} sorties</source>
            <translation>{n} 回の飛行</translation>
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
            <source>{n} violation(s)</source>
            <translation>{n} 件の違反</translation>
        </message>
        <message>
            <source>{m:.3f} m off</source>
            <translation>{m:.3f} m 外れ</translation>
        </message>
        <message>
            <source>monotone</source>
            <translation>単調</translation>
        </message>
        <message>
            <source>{m:.2f} m outside</source>
            <translation>{m:.2f} m はみ出し</translation>
        </message>
        <message>
            <source>0 m (tolerance {tol} m)</source>
            <translation>0 m（許容 {tol} m）</translation>
        </message>
        <message>
            <source>the car's times run backwards</source>
            <translation>車両の時刻が逆行します</translation>
        </message>
        <message>
            <source>the car route leaves the roads by {m:.2f} m</source>
            <translation>車両の経路が道路から {m:.2f} m 外れます</translation>
        </message>
        <message>
            <source>{name}: {value} (limit {limit}); {detail}</source>
            <translation>{name}: {value}（制限 {limit}）; {detail}</translation>
        </message>
        <message>
            <source>{name}: {value} (limit {limit})</source>
            <translation>{name}: {value}（制限 {limit}）</translation>
        </message>
        <message>
            <source>≤ {m:,.0f} m (one battery)</source>
            <translation>≤ {m:,.0f} m（1 バッテリー）</translation>
        </message>
        <message>
            <source>≤ {min:,.2f} min (one battery)</source>
            <translation>≤ {min:,.2f} 分（1 バッテリー）</translation>
        </message>
        <message>
            <source>the longest flies {m:,.0f} m at up to {speed:g} m/s, {acc:g} m/s² to speed up and slow down</source>
            <translation>最長の飛行は {m:,.0f} m、最高 {speed:g} m/s、加減速 {acc:g} m/s²</translation>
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
            <source>sub-area {sid}, UAV {uav}: times run backwards</source>
            <translation>作業区画 {sid}、UAV {uav}: 時刻が逆行します</translation>
        </message>
        <message>
            <source>sub-area {sid}: UAV {uav} is {m:,.0f} m from the car at {min:.1f} min, beyond the {radius:,.0f} m radio range</source>
            <translation>作業区画 {sid}: UAV {uav} が {min:.1f} 分に車両から {m:,.0f} m 離れ、{radius:,.0f} m の通信範囲を超えます</translation>
        </message>
        <message>
            <source>sortie {k} comes within {d:.2f} m of NO_FLY area {area}</source>
            <translation>飛行 {k} が飛行禁止区域 {area} に {d:.2f} m まで近づきます</translation>
        </message>
        <message>
            <source>sub-area {sid} takeoff stop {d:.2f} m from a NO_FLY area</source>
            <translation>作業区画 {sid} の離陸地点が飛行禁止区域から {d:.2f} m</translation>
        </message>
        <message>
            <source>sub-area {sid} landing stop {d:.2f} m from a NO_FLY area</source>
            <translation>作業区画 {sid} の着陸地点が飛行禁止区域から {d:.2f} m</translation>
        </message>
        <message>
            <source>sub-area {sid}, UAV {uav}: {m:,.0f} m at {min:.1f} min</source>
            <translation>作業区画 {sid}、UAV {uav}: {min:.1f} 分に {m:,.0f} m</translation>
        </message>
        <message>
            <source>Battery cycles: {n} for {m} sub-areas ({saved} swaps saved{flown}); {moved} stops moved so that the car drives on while the UAVs fly.</source>
            <translation>バッテリーサイクル: 作業区画 {m} に対して {n} 回（交換 {saved} 回を省略{flown}）。UAV の飛行中に車が先へ進めるよう、停車地点を {moved} か所移しました。</translation>
        </message>
        <message>
            <source>CYCLE must be one of {choices}; got {value!r}.</source>
            <translation>CYCLE は {choices} のいずれかにしてください（指定値: {value!r}）。</translation>
        </message>
        <message>
            <source>Battery cycles: one per sub-area (CYCLE=subarea), {n} in all.</source>
            <translation>バッテリーサイクル: 作業区画ごとに 1 回（CYCLE=subarea）、合計 {n} 回。</translation>
        </message>
        <message>
            <source>Battery cycles: one per sub-area, the paper's plan ({why}), {n} in all.</source>
            <translation>バッテリーサイクル: 作業区画ごとに 1 回、論文どおりの計画（{why}）、合計 {n} 回。</translation>
        </message>
        <message>
            <source>; flown on without a swap: {parts}</source>
            <translation>。交換せずに続けて飛行した区画: {parts}</translation>
        </message>
        <message>
            <source>no plan with cycles over several sub-areas or moved stops was quicker</source>
            <translation>複数区画にまたがるサイクルや停車地点の移動で短くなる計画はありませんでした</translation>
        </message>
        <message>
            <source>one sub-area</source>
            <translation>作業区画が 1 つ</translation>
        </message>
        <message>
            <source>The Python package '{package}' is not installed in the Python that runs QGIS. Install it from Plugins &gt; Coverage planner &gt; Install Python packages… (outside QGIS: pip install -r requirements.txt).</source>
            <translation>Python パッケージ '{package}' が QGIS を動かす Python にインストールされていません。プラグイン &gt; 散布計画ツール &gt; Python パッケージのインストール… からインストールしてください（QGIS の外では: pip install -r requirements.txt）。</translation>
        </message>
        <message>
            <source>sub-area {sid}: {message}</source>
            <translation>作業区画 {sid}: {message}</translation>
        </message>
        <message>
            <source>{layer} feature {fid}</source>
            <translation>{layer} の地物 {fid}</translation>
        </message>
        <message>
            <source>sub-area {sid}</source>
            <translation>作業区画 {sid}</translation>
        </message>
        <message>
            <source>sub-area {sid}, UAV {uav}</source>
            <translation>作業区画 {sid}、UAV {uav}</translation>
        </message>
        <message>
            <source>{text}</source>
            <translation>{text}</translation>
        </message>
        <message>
            <source>UAV_PATHS sortie sub-area {sid}, UAV {uav} (feature {fid})</source>
            <translation>UAV_PATHS の飛行 作業区画 {sid}、UAV {uav}（地物 {fid}）</translation>
        </message>
        <message>
            <source>SPRAY_ALTITUDE must be more than 0 m and at most {top:g} m above the take-off point (got {value:g} m): spraying UAVs fly 2-5 m above the crop.</source>
            <translation>SPRAY_ALTITUDE は離陸地点から 0 m より高く {top:g} m 以下でなければなりません（入力値: {value:g} m）。散布用 UAV は作物の 2～5 m 上を飛びます。</translation>
        </message>
        <message>
            <source>TRANSIT_ALTITUDE must be more than 0 m and at most 120 m (got {value:g} m); leave it empty to fly transit at SPRAY_ALTITUDE.</source>
            <translation>TRANSIT_ALTITUDE は 0 m より高く 120 m 以下でなければなりません（入力値: {value:g} m）。空欄にすると移動も SPRAY_ALTITUDE で飛びます。</translation>
        </message>
        <message>
            <source>FIRMWARE must be one of {choices} (got {value!r}).</source>
            <translation>FIRMWARE は {choices} のいずれかでなければなりません（入力値: {value!r}）。</translation>
        </message>
        <message>
            <source>SPEED must be greater than 0 m/s (got {value!r}).</source>
            <translation>SPEED は 0 m/s より大きくなければなりません（入力値: {value!r}）。</translation>
        </message>
        <message>
            <source>FENCE_MARGIN must be 0 m or more (got {value!r}).</source>
            <translation>FENCE_MARGIN は 0 m 以上でなければなりません（入力値: {value!r}）。</translation>
        </message>
        <message>
            <source>UAV_PATHS sortie sub-area {sid}, UAV {uav}</source>
            <translation>UAV_PATHS の飛行 作業区画 {sid}、UAV {uav}</translation>
        </message>
        <message>
            <source>UAV_PATHS has no features: give the UAV_PATHS layer of a planmission run.</source>
            <translation>UAV_PATHS に地物がありません。planmission の実行で出力した UAV_PATHS レイヤを指定してください。</translation>
        </message>
        <message>
            <source>{label}: its trails reach its take-off or landing point; the path must go from the car to the trails and back.</source>
            <translation>{label}: 散布経路が離陸地点または着陸地点に達しています。経路は車両から散布経路へ行って戻らなければなりません。</translation>
        </message>
        <message>
            <source>UAV_PATHS has two sorties for sub-area {sid}, UAV {uav} (features {a} and {b}): give the layer of one planmission run.</source>
            <translation>UAV_PATHS に作業区画 {sid}、UAV {uav} の飛行が 2 つあります（地物 {a} と {b}）。1 回の planmission の実行のレイヤを指定してください。</translation>
        </message>
        <message>
            <source>{label} has fewer than two vertices: it is not a flight.</source>
            <translation>{label} の頂点が 2 つ未満です。飛行ではありません。</translation>
        </message>
        <message>
            <source>{label} has no M values (seconds since mission start at every vertex): give the UAV_PATHS layer planmission wrote (a LineStringM), not a copy saved without M.</source>
            <translation>{label} に M 値（各頂点のミッション開始からの秒数）がありません。planmission が書き出した UAV_PATHS レイヤ（LineStringM）を指定してください。M なしで保存したコピーは使えません。</translation>
        </message>
        <message>
            <source>{label}: its M values (s since mission start) decrease along the line; the layer was edited or reversed: export the planmission output as written.</source>
            <translation>{label}: M 値（ミッション開始からの秒数）が線に沿って減っています。レイヤが編集されたか反転されています。planmission の出力をそのまま書き出してください。</translation>
        </message>
        <message>
            <source>{label}: start_s ({start:.1f} s) is not the M of its first vertex ({m:.1f} s): the attributes do not belong to this line.</source>
            <translation>{label}: start_s（{start:.1f} 秒）が最初の頂点の M（{m:.1f} 秒）と一致しません。属性がこの線のものではありません。</translation>
        </message>
        <message>
            <source>{label}: end_s ({end:.1f} s) is not the M of its last vertex ({m:.1f} s): the attributes do not belong to this line.</source>
            <translation>{label}: end_s（{end:.1f} 秒）が最後の頂点の M（{m:.1f} 秒）と一致しません。属性がこの線のものではありません。</translation>
        </message>
        <message>
            <source>TRAILS feature {fid} (trail {trail}) belongs to sub-area {sid}, UAV {uav}, but UAV_PATHS has no such sortie: give the TRAILS and UAV_PATHS of the same planmission run.</source>
            <translation>TRAILS の地物 {fid}（散布経路 {trail}）は作業区画 {sid}、UAV {uav} のものですが、UAV_PATHS にその飛行がありません。同じ planmission の実行の TRAILS と UAV_PATHS を指定してください。</translation>
        </message>
        <message>
            <source>TRAILS feature {fid} (trail {trail}) has fewer than two vertices.</source>
            <translation>TRAILS の地物 {fid}（散布経路 {trail}）の頂点が 2 つ未満です。</translation>
        </message>
        <message>
            <source>{label} has no trails in TRAILS: give the TRAILS and UAV_PATHS of the same planmission run.</source>
            <translation>{label} の散布経路が TRAILS にありません。同じ planmission の実行の TRAILS と UAV_PATHS を指定してください。</translation>
        </message>
        <message>
            <source>TRAILS feature {fid} (trail {trail}, seq {seq}) of sub-area {sid}, UAV {uav} is not part of {label} where its seq puts it: give the TRAILS and UAV_PATHS of the same planmission run, unedited.</source>
            <translation>TRAILS の地物 {fid}（散布経路 {trail}、seq {seq}、作業区画 {sid}、UAV {uav}）が、seq が示す位置で {label} の一部になっていません。同じ planmission の実行の、編集していない TRAILS と UAV_PATHS を指定してください。</translation>
        </message>
        <message>
            <source>STOPS: the landing stop of sub-area {sid} is {d:,.0f} m from where {label} ends: give the STOPS of the same planmission run (or leave STOPS empty).</source>
            <translation>STOPS: 作業区画 {sid} の着陸地点が、{label} の終点から {d:,.0f} m 離れています。同じ planmission の実行の STOPS を指定してください（または STOPS を空にしてください）。</translation>
        </message>
        <message>
            <source>STOPS: the takeoff stop of sub-area {sid} is {d:,.0f} m from where {label} starts: give the STOPS of the same planmission run (or leave STOPS empty).</source>
            <translation>STOPS: 作業区画 {sid} の離陸地点が、{label} の始点から {d:,.0f} m 離れています。同じ planmission の実行の STOPS を指定してください（または STOPS を空にしてください）。</translation>
        </message>
        <message>
            <source>sub-area</source>
            <translation>作業区画</translation>
        </message>
        <message>
            <source>UAV</source>
            <translation>UAV</translation>
        </message>
        <message>
            <source>mission items</source>
            <translation>ミッション項目</translation>
        </message>
        <message>
            <source>files</source>
            <translation>ファイル</translation>
        </message>
        <message>
            <source>In {folder}. Whole mission: {files}.</source>
            <translation>フォルダ {folder}。ミッション全体: {files}。</translation>
        </message>
        <message>
            <source>Ground-station files</source>
            <translation>地上局ファイル</translation>
        </message>
        <message>
            <source>{label}: {why}</source>
            <translation>{label}: {why}</translation>
        </message>
        <message>
            <source>{label}: failed ({k} of {n}).</source>
            <translation>{label}: 失敗（{n} 件中 {k} 件目）。</translation>
        </message>
        <message>
            <source>{label}: done ({k} of {n}).</source>
            <translation>{label}: 完了（{n} 件中 {k} 件目）。</translation>
        </message>
        <message>
            <source>{label} has no area left after repair (self-intersecting or collapsed ring): redraw it (Vertex tool / Check Geometries) and run again.</source>
            <translation>{label} は修復後に面積が残りません（自己交差または潰れたリング）。描き直して（頂点ツール / ジオメトリのチェック）、もう一度実行してください。</translation>
        </message>
        <message>
            <source>The layer has no CRS: set the layer's CRS (Layer Properties &gt; Source) and run again.</source>
            <translation>レイヤに CRS がありません。レイヤの CRS を設定して（レイヤのプロパティ &gt; ソース）、もう一度実行してください。</translation>
        </message>
        <message>
            <source>No geometry to choose a local projection from.</source>
            <translation>局所投影を選ぶためのジオメトリがありません。</translation>
        </message>
        <message>
            <source>The layer's CRS is {crs} (degrees) but its coordinates run from ({minx:.6g}, {miny:.6g}) to ({maxx:.6g}, {maxy:.6g}), which are not longitudes and latitudes: set the layer's true CRS (Layer Properties &gt; Source) and run again.</source>
            <translation>レイヤの CRS は {crs}（度）ですが、座標が ({minx:.6g}, {miny:.6g}) から ({maxx:.6g}, {maxy:.6g}) まであり、経度・緯度ではありません。レイヤの正しい CRS を設定して（レイヤのプロパティ &gt; ソース）、もう一度実行してください。</translation>
        </message>
        <message>
            <source>{label} has no geometry: delete the feature or draw its polygon.</source>
            <translation>{label} にジオメトリがありません。地物を削除するか、ポリゴンを描いてください。</translation>
        </message>
        <message>
            <source>{label} is a {type}, not a polygon: use a polygon layer for fields and obstacles.</source>
            <translation>{label} は {type} で、ポリゴンではありません。圃場と散布禁止区域にはポリゴンレイヤを使ってください。</translation>
        </message>
        <message>
            <source>{label}: invalid geometry ({reason}) repaired; area {before:,.1f} -&gt; {after:,.1f} in layer units</source>
            <translation>{label}: 不正なジオメトリ（{reason}）を修復しました。面積 {before:,.1f} -&gt; {after:,.1f}（レイヤの単位）</translation>
        </message>
        <message>
            <source>The {layer} layer has no features: add at least one field polygon.</source>
            <translation>{layer} レイヤに地物がありません。圃場のポリゴンを 1 つ以上加えてください。</translation>
        </message>
        <message>
            <source>The layer's coordinates ({minx:.6g}, {miny:.6g}) to ({maxx:.6g}, {maxy:.6g}) lie outside what its CRS {crs} can project: set the layer's true CRS (Layer Properties &gt; Source).</source>
            <translation>レイヤの座標 ({minx:.6g}, {miny:.6g}) から ({maxx:.6g}, {maxy:.6g}) は、CRS {crs} で投影できる範囲の外です。レイヤの正しい CRS を設定してください（レイヤのプロパティ &gt; ソース）。</translation>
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
            <source>APPLICATION_RATE must be 0 (off) or a number of litres per hectare above 0 (got {value!r}).</source>
            <translation>APPLICATION_RATE は 0（指定なし）か、0 より大きいヘクタールあたりのリットル数でなければなりません（入力値: {value!r}）。</translation>
        </message>
        <message>
            <source>RESERVE must be between 0 and 90 % of FLIGHT_TIME (got {value!r}).</source>
            <translation>RESERVE は FLIGHT_TIME の 0～90 % でなければなりません（入力値: {value!r}）。</translation>
        </message>
        <message>
            <source>ACCELERATION must be 0 (the paper's constant speed) or a number of m/s² above 0 (got {value!r}).</source>
            <translation>ACCELERATION は 0（論文の等速）か、0 より大きい m/s² の数値でなければなりません（入力値: {value!r}）。</translation>
        </message>
        <message>
            <source>CLEARANCE must be 0 or more metres from the NO_FLY areas (got {value!r}).</source>
            <translation>CLEARANCE は飛行禁止区域から 0 m 以上でなければなりません（入力値: {value!r}）。</translation>
        </message>
        <message>
            <source>SERVICE_TIME must be 0 or more minutes (got {value!r}).</source>
            <translation>SERVICE_TIME は 0 分以上でなければなりません（入力値: {value!r}）。</translation>
        </message>
        <message>
            <source>sprays {spray:,.0f} m ({litres:,.1f} L) but one tank sprays {tank:,.0f} m</source>
            <translation>{spray:,.0f} m（{litres:,.1f} L）散布しますが、1 タンクで散布できるのは {tank:,.0f} m です</translation>
        </message>
        <message>
            <source>flies {flight:,.2f} min but one battery flies {battery:,.2f} min</source>
            <translation>{flight:,.2f} 分飛びますが、1 バッテリーで飛べるのは {battery:,.2f} 分です</translation>
        </message>
        <message>
            <source>flies {flight:,.0f} m but one battery flies {battery:,.0f} m</source>
            <translation>{flight:,.0f} m 飛びますが、1 バッテリーで飛べるのは {battery:,.0f} m です</translation>
        </message>
        <message>
            <source>no way from ({ax:.1f}, {ay:.1f}) to ({bx:.1f}, {by:.1f}) in the local frame keeps CLEARANCE ({c:g} m) from the NO_FLY areas: they close every way between.</source>
            <translation>局所座標の ({ax:.1f}, {ay:.1f}) から ({bx:.1f}, {by:.1f}) まで、飛行禁止区域から CLEARANCE（{c:g} m）を保つ道がありません。飛行禁止区域が間の道をすべてふさいでいます。</translation>
        </message>
        <message>
            <source>the point ({x:.1f}, {y:.1f}) of the local frame is within CLEARANCE ({c:g} m) of a NO_FLY area: no UAV may take off, spray or turn there.</source>
            <translation>局所座標の点 ({x:.1f}, {y:.1f}) は飛行禁止区域から CLEARANCE（{c:g} m）以内です。そこでは UAV は離陸・散布・旋回できません。</translation>
        </message>
        <message>
            <source>no way from ({ax:.1f}, {ay:.1f}) to ({bx:.1f}, {by:.1f}) in the local frame keeps CLEARANCE ({c:g} m) from the NO_FLY areas within one battery's flight ({reach:.0f} m) and radio range ({radio:.0f} m).</source>
            <translation>局所座標の ({ax:.1f}, {ay:.1f}) から ({bx:.1f}, {by:.1f}) まで、飛行禁止区域から CLEARANCE（{c:g} m）を保ち、バッテリー 1 本の飛行（{reach:.0f} m）と無線の届く範囲（{radio:.0f} m）に収まる道がありません。</translation>
        </message>
        <message>
            <source>install them into the Python that runs QGIS: python3 -m pip install '{pin}' (in this project: .venv/bin/python -m pip install '{pin}').</source>
            <translation>QGIS を動かす Python にインストールしてください: python3 -m pip install '{pin}'（このプロジェクトでは: .venv/bin/python -m pip install '{pin}'）。</translation>
        </message>
        <message>
            <source>the worker process planning it died on both tries (out of memory, a crash in a solver, or a worker Python that cannot load the planner's packages): plan it again with fewer WORKERS, or WORKERS=1.</source>
            <translation>これを計画するワーカープロセスが 2 回とも終了しました（メモリ不足、ソルバーのクラッシュ、または計画ツールのパッケージを読み込めないワーカーの Python）。WORKERS を減らすか、WORKERS=1 にしてもう一度計画してください。</translation>
        </message>
        <message>
            <source>No Python interpreter for the worker processes next to {exe}: set WORKERS to 1.</source>
            <translation>{exe} のそばにワーカープロセス用の Python インタプリタがありません。WORKERS を 1 にしてください。</translation>
        </message>
        <message>
            <source>ENGINE must be one of {choices} (got {value!r}).</source>
            <translation>ENGINE は {choices} のいずれかでなければなりません（入力値: {value!r}）。</translation>
        </message>
        <message>
            <source>WORKERS must be a whole number of at least 0 (0 = every core; got {value!r}).</source>
            <translation>WORKERS は 0 以上の整数でなければなりません（0 = すべてのコア、入力値: {value!r}）。</translation>
        </message>
        <message>
            <source>ENGINE=dask needs the Python packages dask and distributed: {install} Or use ENGINE=local.</source>
            <translation>ENGINE=dask には Python パッケージ dask と distributed が必要です: {install} または ENGINE=local を使ってください。</translation>
        </message>
        <message>
            <source>task {k}: {why}</source>
            <translation>タスク {k}: {why}</translation>
        </message>
        <message>
            <source>task {k}: its worker process died on every try.</source>
            <translation>タスク {k}: ワーカープロセスが毎回終了しました。</translation>
        </message>
        <message>
            <source>task {k} failed on the Dask cluster: {error}</source>
            <translation>タスク {k} が Dask クラスタで失敗しました: {error}</translation>
        </message>
        <message>
            <source>the sub-area of {area:,.0f} m² in field(s) {shown}</source>
            <translation>圃場 {shown} の {area:,.0f} m² の作業区画</translation>
        </message>
        <message>
            <source>{subarea}: {why}</source>
            <translation>{subarea}: {why}</translation>
        </message>
        <message>
            <source>No feasible partition with up to {limit} sub-areas (the area alone needs {paper}; the search started from {start}). Still failing: {lines}. Raise max_subareas, add roads nearer the fields, or check the fleet figures.</source>
            <translation>作業区画 {limit} 個以内で実現できる分割がありません（面積だけで {paper} 個必要、探索は {start} 個から開始）。まだ通らないもの: {lines}。max_subareas を上げるか、圃場の近くに道路を加えるか、機体の値を確認してください。</translation>
        </message>
        <message>
            <source>stop_candidates must be an (m, 2) array of x, y in metres (got shape {shape}).</source>
            <translation>stop_candidates は x, y（m）の (m, 2) 配列でなければなりません（形状: {shape}）。</translation>
        </message>
        <message>
            <source>The road layer gives no place where the car can park: add drivable roads near the fields, or plan without roads (the car may then park anywhere).</source>
            <translation>道路レイヤに車両が駐車できる場所がありません。圃場の近くに走行できる道路を加えるか、道路なしで計画してください（その場合、車両はどこにでも駐車できます）。</translation>
        </message>
        <message>
            <source>stop_candidates has coordinates that are not finite numbers.</source>
            <translation>stop_candidates に有限の数値でない座標があります。</translation>
        </message>
        <message>
            <source>battery: its {n} trails ({total:,.0f} m) do not pack into {k} sorties of {spray:,.0f} m spray and {flight:,.0f} m flight</source>
            <translation>バッテリー: {n} 本の散布経路（{total:,.0f} m）を、散布 {spray:,.0f} m・飛行 {flight:,.0f} m の飛行 {k} 回に収められません</translation>
        </message>
        <message>
            <source>{lines}{more}. COMM_RADIUS is {radio:,.0f} m and the planner keeps {margin:,.0f} m of it as a margin for GNSS error and where the car parks, so every sprayed point must be within {radius:,.0f} m of a stop: add a road or track near the field, raise COMM_RADIUS, or leave the field out.</source>
            <translation>{lines}{more}。COMM_RADIUS は {radio:,.0f} m で、計画ツールは GNSS の誤差と車両の駐車位置のために {margin:,.0f} m を余裕として取るので、散布するすべての点は停車地点から {radius:,.0f} m 以内でなければなりません。圃場の近くに道路か農道を加えるか、COMM_RADIUS を上げるか、その圃場を外してください。</translation>
        </message>
        <message>
            <source>field {fid}: its farthest point is {b:,.0f} m from the nearest road, so the flight there and back ({both:,.0f} m) alone uses up one battery ({battery:,.0f} m, FLIGHT_TIME {minutes:g} min at {speed:g} m/s): add a road or track nearer the field.</source>
            <translation>圃場 {fid}: 最も遠い点が最寄りの道路から {b:,.0f} m あり、往復（{both:,.0f} m）だけで 1 バッテリー（{battery:,.0f} m、FLIGHT_TIME {minutes:g} 分、{speed:g} m/s）を使い切ります。圃場の近くに道路か農道を加えてください。</translation>
        </message>
        <message>
            <source>snap_fraction must be at least 0 and less than 1 (got {value!r}).</source>
            <translation>snap_fraction は 0 以上 1 未満でなければなりません（入力値: {value!r}）。</translation>
        </message>
        <message>
            <source>{name} must be between {lo:g} and {hi:g} (got {value!r}).</source>
            <translation>{name} は {lo:g} から {hi:g} の間でなければなりません（入力値: {value!r}）。</translation>
        </message>
        <message>
            <source>{name} must be a number of at least 0 (got {value!r}).</source>
            <translation>{name} は 0 以上の数値でなければなりません（入力値: {value!r}）。</translation>
        </message>
        <message>
            <source>weights must be three numbers &gt;= 0, not all 0 (got {value!r}).</source>
            <translation>weights は 0 以上の 3 つの数値で、すべてが 0 ではいけません（入力値: {value!r}）。</translation>
        </message>
        <message>
            <source>{name} must be greater than 0 (got {value!r}).</source>
            <translation>{name} は 0 より大きくなければなりません（入力値: {value!r}）。</translation>
        </message>
        <message>
            <source>narrow must be 'skip' or 'centreline' (got {value!r}).</source>
            <translation>narrow は 'skip' か 'centreline' でなければなりません（入力値: {value!r}）。</translation>
        </message>
        <message>
            <source>fleet must be a Fleet.</source>
            <translation>fleet は Fleet でなければなりません。</translation>
        </message>
        <message>
            <source>There is nothing to spray: the fields (minus obstacles) have no area.</source>
            <translation>散布するものがありません: 圃場（散布禁止区域を除く）に面積がありません。</translation>
        </message>
        <message>
            <source>{name} must be a whole number of at least {lo}{why} (got {value!r}).</source>
            <translation>{name} は {lo} 以上の整数でなければなりません{why}（入力値: {value!r}）。</translation>
        </message>
        <message>
            <source>The farm needs at least {n} sub-areas ({area:,.0f} m² at {cap:,.0f} m² per battery cycle of {k} UAVs) but max_subareas is {limit}: raise max_subareas.</source>
            <translation>この農場には作業区画が少なくとも {n} 個必要です（{area:,.0f} m²、UAV {k} 機の 1 バッテリーサイクルあたり {cap:,.0f} m²）が、max_subareas は {limit} です。max_subareas を上げてください。</translation>
        </message>
        <message>
            <source>battery: its trails are {total:,.0f} m long but {k} tanks spray {cap:,.0f} m</source>
            <translation>バッテリー: 散布経路の長さは {total:,.0f} m ですが、{k} タンクで散布できるのは {cap:,.0f} m です</translation>
        </message>
        <message>
            <source>battery: one trail with the flight to it and back is {worst:,.0f} m but one battery flies {battery:,.0f} m</source>
            <translation>バッテリー: 1 本の散布経路とその往復で {worst:,.0f} m ですが、1 バッテリーで飛べるのは {battery:,.0f} m です</translation>
        </message>
        <message>
            <source> (and {n} more fields)</source>
            <translation>（ほかに {n} 圃場）</translation>
        </message>
        <message>
            <source>field {fid} reaches {far:,.0f} m from the nearest road (stop candidate); every sprayed point must be within {radius:,.0f} m of a stop (COMM_RADIUS {radio:,.0f} m less a {margin:,.0f} m margin): add a road or track near the field, raise COMM_RADIUS, or leave it out.</source>
            <translation>圃場 {fid} は最寄りの道路（停車候補）から {far:,.0f} m まで広がっています。散布するすべての点は停車地点から {radius:,.0f} m 以内でなければなりません（COMM_RADIUS {radio:,.0f} m から余裕 {margin:,.0f} m を引いた値）。圃場の近くに道路か農道を加えるか、COMM_RADIUS を上げるか、その圃場を外してください。</translation>
        </message>
        <message>
            <source>the nearest stop candidate is {d:,.0f} m from its centre, more than the radio radius {radius:,.0f} m</source>
            <translation>最寄りの停車候補が中心から {d:,.0f} m で、通信半径 {radius:,.0f} m を超えます</translation>
        </message>
        <message>
            <source>from the best stop candidate its farthest point is {d:,.0f} m away; the radio radius is {radius:,.0f} m</source>
            <translation>最良の停車候補からでも最も遠い点が {d:,.0f} m あります。通信半径は {radius:,.0f} m です</translation>
        </message>
        <message>
            <source>cluster {c} group {g}</source>
            <translation>クラスタ {c} グループ {g}</translation>
        </message>
        <message>
            <source>cluster {c}</source>
            <translation>クラスタ {c}</translation>
        </message>
        <message>
            <source>{subarea} cannot be split further and is not feasible: {why}.</source>
            <translation>{subarea} はこれ以上分割できず、実現できません: {why}。</translation>
        </message>
        <message>
            <source>FIELDS feature {fields}: a piece of {area:,.0f} m² is left out: no parking place reaches it round the NO_FLY areas (grown by CLEARANCE {c:g} m) within radio range and one battery ({why}); check NO_FLY and CLEARANCE, or add a road nearer it.</source>
            <translation>FIELDS の地物 {fields}: {area:,.0f} m² の部分を外しました: どの駐車場所からも、（CLEARANCE {c:g} m だけ広げた）飛行禁止区域を回って、無線の届く範囲とバッテリー 1 本で届きません（{why}）。NO_FLY と CLEARANCE を確認するか、近くに道路を加えてください。</translation>
        </message>
        <message>
            <source>field {fid} overlaps field(s) {others} by {lost:,.0f} m²: the overlap is planned once, with the earlier field</source>
            <translation>圃場 {fid} は圃場 {others} と {lost:,.0f} m² 重なっています。重なりは先の圃場で 1 回だけ計画します</translation>
        </message>
        <message>
            <source>it is {d:,.0f} m across: no parking point is within {radius:,.0f} m of all of it</source>
            <translation>差し渡しが {d:,.0f} m あります。全体から {radius:,.0f} m 以内の駐車地点がありません</translation>
        </message>
        <message>
            <source>radio: {why}</source>
            <translation>通信: {why}</translation>
        </message>
        <message>
            <source>field {fid} is {near:,.0f} m from the nearest road (stop candidate)</source>
            <translation>圃場 {fid} は最寄りの道路（停車候補）から {near:,.0f} m 離れています</translation>
        </message>
        <message>
            <source>field {fid} reaches {far:,.0f} m from the nearest road (stop candidate); its nearest point is {near:,.0f} m away</source>
            <translation>圃場 {fid} は最寄りの道路（停車候補）から {far:,.0f} m まで広がっています。最も近い点は {near:,.0f} m です</translation>
        </message>
        <message>
            <source>{label}: trying {n} sub-areas: all fit.</source>
            <translation>{label}: {n} 個の作業区画を試行中: すべて収まります。</translation>
        </message>
        <message>
            <source>{label}: trying {n} sub-areas: {bad} do not fit one battery cycle yet, searching on ({why}).</source>
            <translation>{label}: {n} 個の作業区画を試行中: {bad} 個がまだ 1 バッテリーサイクルに収まらないため探索を続けます（{why}）。</translation>
        </message>
        <message>
            <source>No trail fits in any field: {names} is narrower than one {w:g} m swath everywhere (or smaller than one swath square). Check SWATH_WIDTH (metres, e.g. 6.5 for a DJI T16), or that FIELDS holds the fields and not their outlines as thin slivers.</source>
            <translation>どの圃場にも散布経路が入りません: {names} はどこも散布幅 1 本（{w:g} m）より狭いか、散布幅の正方形より小さいです。SWATH_WIDTH（メートル、例: DJI T16 なら 6.5）を確認するか、FIELDS が細い輪郭線ではなく圃場そのものであることを確認してください。</translation>
        </message>
        <message>
            <source>SWATH_WIDTH must be greater than 0 m (got {value!r}).</source>
            <translation>SWATH_WIDTH は 0 m より大きくなければなりません（入力値: {value!r}）。</translation>
        </message>
        <message>
            <source>PATTERN must be one of {choices} (got {value!r}).</source>
            <translation>PATTERN は {choices} のいずれかでなければなりません（入力値: {value!r}）。</translation>
        </message>
        <message>
            <source>NARROW_PARTS must be one of {choices} (got {value!r}).</source>
            <translation>NARROW_PARTS は {choices} のいずれかでなければなりません（入力値: {value!r}）。</translation>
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
            <source>{names}: the NO_FLY areas, grown by CLEARANCE ({c:g} m), close every way into the field from the roads where the car may park, so no UAV can reach it: check NO_FLY (a wood drawn round the field, a gap narrower than twice CLEARANCE), lower CLEARANCE, or leave the field out.</source>
            <translation>{names}: CLEARANCE（{c:g} m）だけ広げた飛行禁止区域が、車両が駐車できる道路から圃場への道をすべてふさいでいるため、どの UAV も届きません。NO_FLY を確認するか（圃場を囲んで描いた林、CLEARANCE の 2 倍より狭い隙間）、CLEARANCE を下げるか、その圃場を外してください。</translation>
        </message>
        <message>
            <source>{names}: the NO_FLY areas, grown by CLEARANCE ({c:g} m), close every way into the field that stays within COMM_RADIUS ({r:g} m) of a place on the roads where the car may park, so no UAV can reach it: check NO_FLY (a wood drawn round the field, a gap narrower than twice CLEARANCE), lower CLEARANCE, or leave the field out.</source>
            <translation>{names}: CLEARANCE（{c:g} m）だけ広げた飛行禁止区域が、車両が駐車できる道路上の場所から COMM_RADIUS（{r:g} m）以内に収まる圃場への道をすべてふさいでいるため、どの UAV も届きません。NO_FLY を確認するか（圃場を囲んで描いた林、CLEARANCE の 2 倍より狭い隙間）、CLEARANCE を下げるか、その圃場を外してください。</translation>
        </message>
        <message>
            <source>FIELDS feature {fid} is left out (all or part of it): the NO_FLY areas, grown by CLEARANCE ({c:g} m), close every way into it from the roads where the car may park; check NO_FLY (a wood drawn round the field, a gap narrower than twice CLEARANCE), lower CLEARANCE, or leave the field out.</source>
            <translation>FIELDS の地物 {fid}（の全部または一部）を外しました: CLEARANCE（{c:g} m）だけ広げた飛行禁止区域が、車両が駐車できる道路からそこへの道をすべてふさいでいます。NO_FLY を確認するか（圃場を囲んで描いた林、CLEARANCE の 2 倍より狭い隙間）、CLEARANCE を下げるか、その圃場を外してください。</translation>
        </message>
        <message>
            <source>FIELDS feature {fid} is left out (all or part of it): the NO_FLY areas, grown by CLEARANCE ({c:g} m), close every way into it that stays within COMM_RADIUS ({r:g} m) of a place on the roads where the car may park; check NO_FLY (a wood drawn round the field, a gap narrower than twice CLEARANCE), lower CLEARANCE, or leave the field out.</source>
            <translation>FIELDS の地物 {fid}（の全部または一部）を外しました: CLEARANCE（{c:g} m）だけ広げた飛行禁止区域が、車両が駐車できる道路上の場所から COMM_RADIUS（{r:g} m）以内に収まるそこへの道をすべてふさいでいます。NO_FLY を確認するか（圃場を囲んで描いた林、CLEARANCE の 2 倍より狭い隙間）、CLEARANCE を下げるか、その圃場を外してください。</translation>
        </message>
        <message>
            <source>{names} and more</source>
            <translation>{names} ほか</translation>
        </message>
        <message>
            <source>{names}: the NO_FLY areas, grown by CLEARANCE ({c:g} m), cover the whole field, so no UAV may spray it: leave it out of FIELDS, check that NO_FLY holds only buildings, woods and corridors (not the fields), or lower CLEARANCE.</source>
            <translation>{names}: CLEARANCE（{c:g} m）だけ広げた飛行禁止区域が圃場全体を覆うため、どの UAV も散布できません。その圃場を FIELDS から外すか、NO_FLY が建物・林・通路だけ（圃場ではない）であることを確認するか、CLEARANCE を下げてください。</translation>
        </message>
        <message>
            <source>The car cannot reach every field from the depot: the roads next to {which} are on a piece of the road network not connected to the depot's. Join the pieces in ROADS (a missing track or a junction without a shared vertex), or plan those fields separately.</source>
            <translation>車両がデポからすべての圃場に行けません: {which} の隣の道路は、デポの道路網とつながっていない部分にあります。ROADS の途切れをつなぐか（欠けた農道、頂点を共有しない交差点）、それらの圃場を別に計画してください。</translation>
        </message>
        <message>
            <source>Partition: {n} sub-areas (the paper's count {paper}) in {s:.1f} s.</source>
            <translation>分割: 作業区画 {n} 個（論文の個数 {paper}）、{s:.1f} 秒。</translation>
        </message>
        <message>
            <source>The plan checker rejected the plan, so nothing was written: {problems}</source>
            <translation>計画チェックが計画を却下したため、何も書き出していません: {problems}</translation>
        </message>
        <message>
            <source>The DEPOT point</source>
            <translation>DEPOT の点</translation>
        </message>
        <message>
            <source>the farm's centre</source>
            <translation>農場の中心</translation>
        </message>
        <message>
            <source>{label} ({area:,.0f} m²)</source>
            <translation>{label}（{area:,.0f} m²）</translation>
        </message>
        <message>
            <source>field {fid} (the nearest road the car can reach from the depot is {d:,.0f} m away)</source>
            <translation>圃場 {fid}（デポから車両が行ける最寄りの道路まで {d:,.0f} m）</translation>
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
            <source>{trails}'s trails lie {got:.1f} m apart, but SWATH_WIDTH is {w:g} m: the ground sprayed is measured with SWATH_WIDTH, so the rest would leave strips unsprayed or spray some twice. Set SWATH_WIDTH to the plan's ({got:.1f} m, e.g. 6.5 for a DJI T16) and run again.</source>
            <translation>{trails} のトレイルの間隔は {got:.1f} m ですが、SWATH_WIDTH は {w:g} m です。散布済みの範囲は SWATH_WIDTH で測るため、このままでは残りの計画に散布されない帯や二重散布が生じます。SWATH_WIDTH を計画の値（{got:.1f} m、例: DJI T16 なら 6.5）にして再実行してください。</translation>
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
            <source>Partition of the ground left: {n} sub-areas ({first}–{last}) in {s:.1f} s.</source>
            <translation>残りの地面の分割: 作業区画 {n} 個（{first}～{last}）、{s:.1f} 秒。</translation>
        </message>
        <message>
            <source>The plan checker rejected the plan of the ground left, so nothing was written: {problems}</source>
            <translation>計画チェックが残りの地面の計画を却下したため、何も書き出していません: {problems}</translation>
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
            <source>CAR_POSITION is {d:,.0f} m from the nearest drivable road; the car starts from that road. Move the point onto the road where the car stands if that is wrong.</source>
            <translation>CAR_POSITION は最寄りの走行可能な道路から {d:,.0f} m 離れています。車両はその道路から出発します。違う場合は、点を車両のいる道路上に移してください。</translation>
        </message>
        <message>
            <source>Neither COMPLETED nor SPRAYED says anything was done: the whole farm is planned, from where the car stands.</source>
            <translation>COMPLETED にも SPRAYED にも済んだ作業がありません: 車両のいる場所から農場全体を計画します。</translation>
        </message>
        <message>
            <source>{n} piece(s) of unsprayed ground ({m2:,.0f} m² in all), narrower than one {w:g} m swath or smaller than one swath square, along the ground sprayed already and the field edges: left unsprayed (a swath there would spray the sprayed ground again or outside the field); spray them by hand if they matter.</source>
            <translation>散布済みの地面と圃場の縁に沿った未散布の地面 {n} 片（合計 {m2:,.0f} m²）は、散布幅 {w:g} m より狭いか散布幅の正方形より小さいため、散布しません（そこに散布経路を置くと、散布済みの地面か圃場の外にかかります）。必要なら手で散布してください。</translation>
        </message>
        <message>
            <source>Fields the plan did not cover (added since the plan) are planned whole: {fields}.</source>
            <translation>計画に含まれていなかった圃場（計画後に追加）は全体を計画します: {fields}。</translation>
        </message>
        <message>
            <source>Sub-area(s) {ids} of the plan lie mostly outside FIELDS (removed since the plan?): their ground outside FIELDS is not planned.</source>
            <translation>計画の作業区画 {ids} の大部分が FIELDS の外にあります（計画後に削除？）: FIELDS の外の地面は計画しません。</translation>
        </message>
        <message>
            <source>{m2:,.0f} m² is sprayed twice: the new swaths reach over ground COMPLETED or SPRAYED already (where the ground left meets it).</source>
            <translation>{m2:,.0f} m² を二度散布します: 新しい散布幅が、COMPLETED または SPRAYED で散布済みの地面にかかります（残りの地面と接する所）。</translation>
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
            <source>Nothing completed: the car starts from the depot.</source>
            <translation>済んだ作業がありません: 車両はデポから出発します。</translation>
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
            <source>Mission time against its bound T*</source>
            <translation>作業時間と下限 T* の比較</translation>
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
            <source>battery cycles (CYCLE)</source>
            <translation>バッテリーサイクル（CYCLE）</translation>
        </message>
        <message>
            <source>fewest cycles the tanks need</source>
            <translation>タンク容量から必要な最少サイクル数</translation>
        </message>
        <message>
            <source>T* = spraying / K + (fewest cycles − 1) · service</source>
            <translation>T* = 散布時間 / K + (最少サイクル数 − 1)・補給時間</translation>
        </message>
        <message>
            <source>mission time / T*</source>
            <translation>作業時間 / T*</translation>
        </message>
        <message>
            <source>gap: swaps beyond the fewest</source>
            <translation>差の内訳: 最少を超える交換</translation>
        </message>
        <message>
            <source>gap: car driving with every UAV on it</source>
            <translation>差の内訳: 全 UAV を載せた車の走行</translation>
        </message>
        <message>
            <source>gap: UAV transit (per UAV)</source>
            <translation>差の内訳: UAV の移動飛行（1 機あたり）</translation>
        </message>
        <message>
            <source>gap: UAVs waiting on the car (per UAV)</source>
            <translation>差の内訳: 車上で待つ UAV（1 機あたり）</translation>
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
            <source>Sub-areas flown on without a swap: {}.</source>
            <translation>交換せずに続けて飛行した区画: {}。</translation>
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
            <source>The car cannot reach sub-area{s} {names} from {label}: their roads are on a separate piece of the road network ({km}) from the depot's ({depot_km:.1f} km). Join the pieces in ROADS (a missing link, or a track drawn without a shared vertex: snap it, or node the layer at crossings), or move the depot.</source>
            <translation>車両が {label} から作業区画 {names} に行けません: その道路はデポの道路網（{depot_km:.1f} km）とは別の部分（{km}）にあります。ROADS の途切れをつなぐか（欠けた道路、または頂点を共有せずに描いた道路: スナップするか、交差点でレイヤにノードを作ってください）、デポを移してください。</translation>
        </message>
        <message>
            <source>The parking spacing along roads must be more than 0 m (got {value!r}).</source>
            <translation>道路沿いの駐車候補の間隔は 0 m より大きくなければなりません（入力値: {value!r}）。</translation>
        </message>
        <message>
            <source>{label} has {n} lines but none of a drivable class ({found}): the car drives only on {drivable}. Use a layer with the farm tracks and roads the car can take, or add their class to the drivable classes.</source>
            <translation>{label} には {n} 本の線がありますが、車が走れる種類のものがありません（{found}）。車両が走るのは {drivable} だけです。車両が通れる農道と道路のレイヤを使うか、その種類を走行可能な種類に加えてください。</translation>
        </message>
        <message>
            <source>No road joins node {a} at ({ax:.0f}, {ay:.0f}) and node {b} at ({bx:.0f}, {by:.0f}): they are on separate pieces of the road network.</source>
            <translation>ノード {a}（{ax:.0f}, {ay:.0f}）とノード {b}（{bx:.0f}, {by:.0f}）を結ぶ道路がありません。道路網の別々の部分にあります。</translation>
        </message>
        <message>
            <source>{label} is a {type}, not a line: use a line layer of roads and farm tracks.</source>
            <translation>{label} は {type} で、線ではありません。道路と農道の線レイヤを使ってください。</translation>
        </message>
        <message>
            <source>the depot</source>
            <translation>デポ</translation>
        </message>
        <message>
            <source>no class</source>
            <translation>種類なし</translation>
        </message>
        <message>
            <source>farm {farm}: failed ({k} of {n}).</source>
            <translation>農場 {farm}: 失敗（{n} 件中 {k} 件目）。</translation>
        </message>
        <message>
            <source>FIELDS features {shown} have no {field} value ({n} of {total}): give every field its farm in {field}, or leave FARM_FIELD empty to plan one farm.</source>
            <translation>FIELDS の地物 {shown} に {field} の値がありません（{total} 件中 {n} 件）。すべての圃場の {field} に農場を入れるか、1 つの農場として計画するなら FARM_FIELD を空にしてください。</translation>
        </message>
        <message>
            <source>farm {farm}: planned ({k} of {n}).</source>
            <translation>農場 {farm}: 計画済み（{n} 件中 {k} 件目）。</translation>
        </message>
        <message>
            <source>farm</source>
            <translation>圃場</translation>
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
            <translation>作業時間 h</translation>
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
            <source>planned in s</source>
            <translation>計画時間 s</translation>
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
            <source>Spraying plans: {} farms</source>
            <translation>散布作業計画: {} 農場</translation>
        </message>
        <message>
            <source>DEPOT has two points with {field} = {key}: keep one depot per farm.</source>
            <translation>DEPOT に {field} = {key} の点が 2 つあります。農場ごとにデポは 1 つにしてください。</translation>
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
            <source>every farm planned</source>
            <translation>すべての農場を計画しました</translation>
        </message>
        <message>
            <source>{} farm(s) not planned: {}</source>
            <translation>計画できなかった農場 {} 件: {}</translation>
        </message>
        <message>
            <source>its path has fewer than two points</source>
            <translation>経路の点が 2 つ未満です</translation>
        </message>
        <message>
            <source>its path does not start at its entry and end at its exit</source>
            <translation>経路が進入点で始まり退出点で終わっていません</translation>
        </message>
        <message>
            <source>its path is not the open trail flown end to end</source>
            <translation>経路が開いた散布経路を端から端まで飛んでいません</translation>
        </message>
        <message>
            <source>a loop must be left where it was entered</source>
            <translation>ループは入った点で出なければなりません</translation>
        </message>
        <message>
            <source>its path is {path:,.1f} m long but the loop is {loop:,.1f} m (not flown whole)</source>
            <translation>経路の長さは {path:,.1f} m ですが、ループは {loop:,.1f} m です（全周を飛んでいません）</translation>
        </message>
        <message>
            <source>its path leaves the trail (a point is {dist:.3g} m off it)</source>
            <translation>経路が散布経路から外れています（ある点が {dist:.3g} m 離れています）</translation>
        </message>
        <message>
            <source>its path skips a corner of the loop</source>
            <translation>経路がループの角を飛ばしています</translation>
        </message>
        <message>
            <source>two trails share an id</source>
            <translation>2 本の散布経路が同じ ID です</translation>
        </message>
        <message>
            <source>{n} sorties but the fleet has {k} UAVs (one sortie each per cycle)</source>
            <translation>飛行が {n} 回ありますが、機体は {k} 機です（1 サイクルに各 1 回）</translation>
        </message>
        <message>
            <source>{label}: UAV number must be 1..{k}</source>
            <translation>{label}: UAV 番号は 1..{k} でなければなりません</translation>
        </message>
        <message>
            <source>{label}: the sortie {problem}</source>
            <translation>{label}: この飛行は{problem}</translation>
        </message>
        <message>
            <source>UAV {uav} flies {n} sorties in one battery cycle</source>
            <translation>UAV {uav} が 1 バッテリーサイクルで {n} 回飛行します</translation>
        </message>
        <message>
            <source>trail {trail} ({length:,.0f} m) is not flown</source>
            <translation>散布経路 {trail}（{length:,.0f} m）を飛ぶ機体がありません</translation>
        </message>
        <message>
            <source>{label}: flies trail {trail}, which is not one of the sub-area's trails</source>
            <translation>{label}: 散布経路 {trail} を飛びますが、作業区画の散布経路ではありません</translation>
        </message>
        <message>
            <source>{label}: trail {trail}: {why}</source>
            <translation>{label}: 散布経路 {trail}: {why}</translation>
        </message>
        <message>
            <source>{label}: trail {trail}: its path repeats a point</source>
            <translation>{label}: 散布経路 {trail}: 経路に同じ点が繰り返されています</translation>
        </message>
        <message>
            <source>trail {trail} is flown by {n} UAVs ({uavs})</source>
            <translation>散布経路 {trail} を {n} 機の UAV が飛びます（{uavs}）</translation>
        </message>
        <message>
            <source>trail {trail} is flown {n} times</source>
            <translation>散布経路 {trail} を {n} 回飛びます</translation>
        </message>
        <message>
            <source>sub-area {sid}: {what} {d:,.0f} m from the car's stop, beyond the {radius:,.0f} m radio range (COMM_RADIUS), at {at} in the layer's CRS. Give the sub-area a stop nearer its middle (STOPS or ROADS), make it smaller, or raise COMM_RADIUS if your radios reach farther.</source>
            <translation>作業区画 {sid}: {what} {d:,.0f} m 車両の停車地点から離れ、{radius:,.0f} m の通信範囲（COMM_RADIUS）を超えます。位置はレイヤの CRS で {at}。作業区画の中央近くに停車地点を与えるか（STOPS または ROADS）、作業区画を小さくするか、無線がもっと届くなら COMM_RADIUS を上げてください。</translation>
        </message>
        <message>
            <source>its centroid (no STOPS and no ROADS: the car is assumed to park there)</source>
            <translation>その重心（STOPS も ROADS もないため、車両はそこに駐車するものとします）</translation>
        </message>
        <message>
            <source>sub-area {sid}: no stop to plan it from.</source>
            <translation>作業区画 {sid}: 計画の起点になる停車地点がありません。</translation>
        </message>
        <message>
            <source>The fitness has three weights W1, W2, W3 (got {n}).</source>
            <translation>適応度の重みは W1、W2、W3 の 3 つです（入力値: {n} 個）。</translation>
        </message>
        <message>
            <source>W1, W2 and W3 are all 0: at least one weight of the fitness must be above 0.</source>
            <translation>W1、W2、W3 がすべて 0 です。適応度の重みの少なくとも 1 つは 0 より大きくなければなりません。</translation>
        </message>
        <message>
            <source>Nothing is left to spray: the obstacles and NO_FLY areas cover every field.</source>
            <translation>散布する場所が残っていません。散布禁止区域と飛行禁止区域がすべての圃場を覆っています。</translation>
        </message>
        <message>
            <source>{n} sub-area ids for {m} sub-areas.</source>
            <translation>作業区画 {m} 個に対して作業区画 ID が {n} 個です。</translation>
        </message>
        <message>
            <source>the parking place on ROADS nearest the whole sub-area</source>
            <translation>作業区画全体に最も近い ROADS 上の駐車地点</translation>
        </message>
        <message>
            <source>the centre of its smallest enclosing circle (no STOPS and no ROADS: the car is assumed to park there)</source>
            <translation>最小包含円の中心（STOPS も ROADS もないため、車両はそこに駐車するものとします）</translation>
        </message>
        <message>
            <source> (the GA keeps its best fifth each generation)</source>
            <translation>（GA は各世代で上位 5 分の 1 を残します）</translation>
        </message>
        <message>
            <source>SUBAREAS has no features: run partitionfarm first, or draw the sub-areas.</source>
            <translation>SUBAREAS に地物がありません。先に partitionfarm を実行するか、作業区画を描いてください。</translation>
        </message>
        <message>
            <source>No sub-area has a trail: every sub-area is narrower than one swath.</source>
            <translation>どの作業区画にも散布経路がありません。すべての作業区画が散布幅 1 本より狭いです。</translation>
        </message>
        <message>
            <source>sub-area {sid}: the UAV plan failed its check, so nothing was written: {problems}</source>
            <translation>作業区画 {sid}: UAV の計画がチェックに通らなかったため、何も書き出していません: {problems}</translation>
        </message>
        <message>
            <source>{layer} feature {fid} has no whole-number {name} (got {value!r}): use the {layer} output of planuavpaths.</source>
            <translation>{layer} の地物 {fid} に整数の {name} がありません（入力値: {value!r}）。planuavpaths の {layer} 出力を使ってください。</translation>
        </message>
        <message>
            <source>{layer} feature {fid} has no geometry.</source>
            <translation>{layer} の地物 {fid} にジオメトリがありません。</translation>
        </message>
        <message>
            <source>{layer} feature {fid} is a {type}; each feature must be one line.</source>
            <translation>{layer} の地物 {fid} は {type} です。各地物は 1 本の線でなければなりません。</translation>
        </message>
        <message>
            <source>TRAILS has trails for sub-area {sid}, UAV {uav} (e.g. trail {tid}) but UAV_PATHS has no sortie for them: use the TRAILS and UAV_PATHS of the same planuavpaths run.</source>
            <translation>TRAILS に作業区画 {sid}、UAV {uav} の散布経路（例: 散布経路 {tid}）がありますが、UAV_PATHS にその飛行がありません。同じ planuavpaths の実行の TRAILS と UAV_PATHS を使ってください。</translation>
        </message>
        <message>
            <source>UAV_PATHS has no features: run planuavpaths first.</source>
            <translation>UAV_PATHS に地物がありません。先に planuavpaths を実行してください。</translation>
        </message>
        <message>
            <source>TRAILS has no features: run planuavpaths first.</source>
            <translation>TRAILS に地物がありません。先に planuavpaths を実行してください。</translation>
        </message>
        <message>
            <source>The plan checker rejected the car plan, so nothing was written: {problems}</source>
            <translation>計画チェックが車両の計画を却下したため、何も書き出していません: {problems}</translation>
        </message>
        <message>
            <source>SUBAREAS feature {fid}: subarea_id is {value!r}, not a whole number: number the sub-areas 1, 2, ... (or delete the subarea_id field to use the feature ids).</source>
            <translation>SUBAREAS の地物 {fid}: subarea_id が {value!r} で、整数ではありません。作業区画に 1, 2, ... と番号を付けてください（または subarea_id フィールドを削除して地物 ID を使ってください）。</translation>
        </message>
        <message>
            <source>SUBAREAS features {a} and {b} both have subarea_id {sid}: every sub-area needs its own id.</source>
            <translation>SUBAREAS の地物 {a} と {b} がどちらも subarea_id {sid} です。作業区画ごとに別の ID が必要です。</translation>
        </message>
        <message>
            <source>STOPS feature {k} has no point: delete it or draw the stop.</source>
            <translation>STOPS の地物 {k} に点がありません。削除するか、停車地点を描いてください。</translation>
        </message>
        <message>
            <source>STOPS feature {k}: subarea_id is {value!r}; each stop needs the subarea_id of its sub-area (the STOPS output of partitionfarm has it).</source>
            <translation>STOPS の地物 {k}: subarea_id が {value!r} です。各停車地点には作業区画の subarea_id が必要です（partitionfarm の STOPS 出力にあります）。</translation>
        </message>
        <message>
            <source>STOPS feature {k}: kind is {value!r}; it must be takeoff, landing, or empty (both).</source>
            <translation>STOPS の地物 {k}: kind が {value!r} です。takeoff、landing、または空（両方）でなければなりません。</translation>
        </message>
        <message>
            <source>STOPS has points for sub-area(s) {ids}, which are not in SUBAREAS: ignored.</source>
            <translation>STOPS に SUBAREAS にない作業区画 {ids} の点があります。無視しました。</translation>
        </message>
        <message>
            <source>The STOPS take-off of sub-area {sid}</source>
            <translation>作業区画 {sid} の STOPS の離陸地点</translation>
        </message>
        <message>
            <source>The STOPS landing of sub-area {sid}</source>
            <translation>作業区画 {sid} の STOPS の着陸地点</translation>
        </message>
        <message>
            <source>ROADS has no place where the car may park (only motorways or trunk roads): add the farm tracks to ROADS.</source>
            <translation>ROADS に車両が駐車できる場所がありません（高速道路か幹線道路だけです）。農道を ROADS に加えてください。</translation>
        </message>
        <message>
            <source>SUBAREAS feature {fid} (sub-area {sid}) has nothing to spray: the obstacles cover it. Delete it from SUBAREAS or redraw it.</source>
            <translation>SUBAREAS の地物 {fid}（作業区画 {sid}）には散布する場所がありません。散布禁止区域が覆っています。SUBAREAS から削除するか、描き直してください。</translation>
        </message>
        <message>
            <source>a trail reaches</source>
            <translation>散布経路が</translation>
        </message>
        <message>
            <source>TRAILS features {a} and {b} have the same trail_id {tid}.</source>
            <translation>TRAILS の地物 {a} と {b} が同じ trail_id {tid} です。</translation>
        </message>
        <message>
            <source>UAV_PATHS features {a} and {b} are both sub-area {sid}, UAV {uav}: a UAV flies one sortie per sub-area.</source>
            <translation>UAV_PATHS の地物 {a} と {b} がどちらも作業区画 {sid}、UAV {uav} です。UAV は作業区画ごとに 1 回飛行します。</translation>
        </message>
        <message>
            <source>UAV_PATHS feature {fid} (sub-area {sid}, UAV {uav}) has no trails in TRAILS: use the TRAILS and UAV_PATHS of the same planuavpaths run.</source>
            <translation>UAV_PATHS の地物 {fid}（作業区画 {sid}、UAV {uav}）の散布経路が TRAILS にありません。同じ planuavpaths の実行の TRAILS と UAV_PATHS を使ってください。</translation>
        </message>
        <message>
            <source>sub-area {sid}, UAV {uav}: two TRAILS features have the same seq.</source>
            <translation>作業区画 {sid}、UAV {uav}: 2 つの TRAILS 地物が同じ seq です。</translation>
        </message>
        <message>
            <source>sub-area {sid}, UAV {uav}: UAV_PATHS feature {fid} ({path:,.0f} m) does not fly the trails TRAILS gives for it ({flown:,.0f} m with the legs between them): use the TRAILS and UAV_PATHS of the same planuavpaths run.</source>
            <translation>作業区画 {sid}、UAV {uav}: UAV_PATHS の地物 {fid}（{path:,.0f} m）が、TRAILS が示す散布経路（間の移動を含めて {flown:,.0f} m）を飛んでいません。同じ planuavpaths の実行の TRAILS と UAV_PATHS を使ってください。</translation>
        </message>
        <message>
            <source>ROADS has {n} pieces; the car parks on the largest ({km:.1f} km).</source>
            <translation>ROADS は {n} つの部分に分かれています。車両は最大の部分（{km:.1f} km）に駐車します。</translation>
        </message>
        <message>
            <source>STOPS has two landing points for sub-area {sid}: keep one.</source>
            <translation>STOPS に作業区画 {sid} の着陸地点が 2 つあります。1 つにしてください。</translation>
        </message>
        <message>
            <source>sub-area {sid} (SUBAREAS feature {fid}): no trail fits in it (every part is narrower than one {w:g} m swath), so it is left out.</source>
            <translation>作業区画 {sid}（SUBAREAS の地物 {fid}）: 散布経路が入りません（どの部分も散布幅 1 本 {w:g} m より狭い）ので外しました。</translation>
        </message>
        <message>
            <source>sub-area {sid}: take-off and landing at {where}, {at}.</source>
            <translation>作業区画 {sid}: 離着陸地点は{where}、{at}。</translation>
        </message>
        <message>
            <source>UAV {uav} flies</source>
            <translation>UAV {uav} が</translation>
        </message>
        <message>
            <source>TRAILS feature {fid} (trail {tid}) has fewer than two distinct points.</source>
            <translation>TRAILS の地物 {fid}（散布経路 {tid}）の異なる点が 2 つ未満です。</translation>
        </message>
        <message>
            <source>STOPS has two takeoff points for sub-area {sid}: keep one.</source>
            <translation>STOPS に作業区画 {sid} の離陸地点が 2 つあります。1 つにしてください。</translation>
        </message>
        <message>
            <source>FIELDS feature {fid}: the obstacles cover it, so it has nothing to spray.</source>
            <translation>FIELDS の地物 {fid}: 散布禁止区域が覆っているため、散布する場所がありません。</translation>
        </message>
        <message>
            <source>{what} lies within CLEARANCE ({c:g} m) of a NO_FLY area, where no UAV may take off or land: move it onto a road outside the NO_FLY areas, or lower CLEARANCE.</source>
            <translation>{what}は飛行禁止区域から CLEARANCE（{c:g} m）以内にあり、そこでは UAV は離着陸できません。飛行禁止区域の外の道路上に移すか、CLEARANCE を下げてください。</translation>
        </message>
        <message>
            <source>The main piece of the road network has no place where the car may park (only motorways or trunk roads): add the farm tracks to ROADS.</source>
            <translation>道路網の主な部分に車両が駐車できる場所がありません（高速道路か幹線道路だけです）。農道を ROADS に加えてください。</translation>
        </message>
        <message>
            <source>APPLICATION_RATE {rate:g} L/ha lets one {tank:g} L tank spray {m:,.0f} m of a {w:g} m swath, less than one straight run of the trails ({longest:,.0f} m in {where}): at most {works:,.1f} L/ha works with this tank and swath (or give TANK_VOLUME the tank's real litres).</source>
            <translation>APPLICATION_RATE {rate:g} L/ha では、{tank:g} L のタンク 1 つで散布幅 {w:g} m を {m:,.0f} m しか散布できず、散布経路の 1 本の直線（{where} の {longest:,.0f} m）より短くなります。このタンクと散布幅で使えるのは {works:,.1f} L/ha までです（または TANK_VOLUME にタンクの実際のリットル数を入れてください）。</translation>
        </message>
        <message>
            <source>No DEPOT given: the car starts from the road node nearest {centre} ({x:.0f}, {y:.0f} in the local frame).</source>
            <translation>DEPOT の指定なし: 車両は{centre}に最も近い道路ノード（局所座標で {x:.0f}, {y:.0f}）から出発します。</translation>
        </message>
        <message>
            <source>DEPOT cannot be snapped: the road graph has no node.</source>
            <translation>DEPOT をスナップできません: 道路グラフにノードがありません。</translation>
        </message>
        <message>
            <source>DEPOT is {km:,.1f} km from the nearest drivable road of ROADS, so the car's way from it is unknown: put the depot point where the car starts on the farm's roads, add the roads that lead to it to ROADS, or leave DEPOT empty (the car then starts on the road nearest the farm).</source>
            <translation>DEPOT は ROADS の最寄りの走行可能な道路から {km:,.1f} km 離れているため、そこからの車両の道がわかりません。デポの点を農場の道路上の車両の出発地点に置くか、そこへ通じる道路を ROADS に加えるか、DEPOT を空にしてください（その場合、車両は農場に最も近い道路から出発します）。</translation>
        </message>
        <message>
            <source>DEPOT is {d:,.0f} m from the nearest drivable road; the car starts from that road instead. Move the depot point onto the road network if that is wrong.</source>
            <translation>DEPOT は最寄りの走行可能な道路から {d:,.0f} m 離れています。車両はその道路から出発します。違う場合はデポの点を道路網の上に移してください。</translation>
        </message>
        <message>
            <source>DEPOT lies inside FIELDS feature {fid}; the car starts from the nearest drivable road, {d:,.0f} m away. Move the depot point onto the road if that is wrong.</source>
            <translation>DEPOT が FIELDS の地物 {fid} の中にあります。車両は {d:,.0f} m 離れた最寄りの走行可能な道路から出発します。違う場合はデポの点を道路上に移してください。</translation>
        </message>
        <message>
            <source>the sub-areas' centre</source>
            <translation>作業区画群の中心</translation>
        </message>
        <message>
            <source>sub-area {sid}, UAV {uav}: the sortie would take off at ({x:.1f}, {y:.1f}) but the car stops at ({cx:.1f}, {cy:.1f}): rebuild the sorties with apply_stops().</source>
            <translation>作業区画 {sid}、UAV {uav}: この飛行は ({x:.1f}, {y:.1f}) で離陸しますが、車両は ({cx:.1f}, {cy:.1f}) に停まります。apply_stops() で飛行を作り直してください。</translation>
        </message>
        <message>
            <source>sub-area {sid}, UAV {uav}: the sortie would land at ({x:.1f}, {y:.1f}) but the car stops at ({cx:.1f}, {cy:.1f}): rebuild the sorties with apply_stops().</source>
            <translation>作業区画 {sid}、UAV {uav}: この飛行は ({x:.1f}, {y:.1f}) で着陸しますが、車両は ({cx:.1f}, {cy:.1f}) に停まります。apply_stops() で飛行を作り直してください。</translation>
        </message>
        <message>
            <source>field {fid}: {message}</source>
            <translation>圃場 {fid}: {message}</translation>
        </message>
        <message>
            <source>{n} part of {area} is</source>
            <translation>{n} 箇所（{area}）は</translation>
        </message>
        <message>
            <source>SWATH_WIDTH must be a number greater than 0 m (got {value!r}).</source>
            <translation>SWATH_WIDTH は 0 m より大きい数値でなければなりません（入力値: {value!r}）。</translation>
        </message>
        <message>
            <source>the whole field ({area}) is</source>
            <translation>圃場全体（{area}）は</translation>
        </message>
        <message>
            <source>{n} parts of {area} are</source>
            <translation>{n} 箇所（計 {area}）は</translation>
        </message>
        <message>
            <source>obstacles cover the whole field; nothing to spray, field skipped.</source>
            <translation>散布禁止区域が圃場全体を覆っています。散布するものがないため、この圃場は飛ばします。</translation>
        </message>
        <message>
            <source>the sprayable area ({area}) is too small to spray; field skipped.</source>
            <translation>散布可能な面積（{area}）が小さすぎて散布できません。この圃場は飛ばします。</translation>
        </message>
        <message>
            <source>{what} narrower than one swath ({w:g} m) and left unsprayed (only a centre-line pass, drifting beyond the edges, could spray it).</source>
            <translation>{what}散布幅 1 本（{w:g} m）より狭く、散布しません（縁の外へ薬剤が流れる中心線の 1 回通過でしか散布できません）。</translation>
        </message>
        <message>
            <source>{what} narrower than one swath ({w:g} m) and gets a centre-line pass; the swath sprays up to {r:g} m past the edges there (drift, overspray).</source>
            <translation>{what}散布幅 1 本（{w:g} m）より狭く、中心線を 1 回通過して散布します。そこでは縁の外 {r:g} m まで薬剤がかかります（ドリフト、区域外散布）。</translation>
        </message>
        <message>
            <source>{what} narrower than one swath ({w:g} m) and gets a centre-line pass; the swath sprays up to {r:g} m past the edges there (drift, overspray). {missed} of it got no pass.</source>
            <translation>{what}散布幅 1 本（{w:g} m）より狭く、中心線を 1 回通過して散布します。そこでは縁の外 {r:g} m まで薬剤がかかります（ドリフト、区域外散布）。うち {missed} は通過がありません。</translation>
        </message>
        <message>
            <source>{what} narrower than one swath ({w:g} m) and left unsprayed.</source>
            <translation>{what}散布幅 1 本（{w:g} m）より狭く、散布しません。</translation>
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
            <source>{} ('{}'): feature {} could not be reprojected from {} to {} (the coordinate transform gave no finite coordinates). Check that the layer's CRS is the one its coordinates are in (Layer Properties &gt; Source), or save the layer in the FIELDS layer's CRS and run again.</source>
            <translation>{0}（'{1}'）: 地物 {2} を {3} から {4} へ再投影できませんでした（座標変換で有限の座標が得られませんでした）。レイヤの CRS が座標の実際の CRS か確認するか（レイヤのプロパティ &gt; ソース）、レイヤを FIELDS レイヤの CRS で保存し直して再実行してください。</translation>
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
            <source>GDAL has no LIBKML driver here: install GDAL with libkml to write KML.</source>
            <translation>この環境の GDAL に LIBKML ドライバがありません。KML を書き出すには libkml 付きの GDAL をインストールしてください。</translation>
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
            <source>{} is empty.</source>
            <translation>{} が空です。</translation>
        </message>
        <message>
            <source>UAV_PATHS ('{}') has no M values (seconds since mission start at every vertex): give the UAV_PATHS layer planmission wrote (a LineStringM; a copy saved as plain LineString loses the times).</source>
            <translation>UAV_PATHS（'{}'）に M 値（各頂点の作業開始からの秒）がありません。planmission が書き出した UAV_PATHS レイヤ（LineStringM）を指定してください（通常の LineString として保存したコピーでは時刻が失われます）。</translation>
        </message>
        <message>
            <source>{} is empty: give the folder to write the mission files into.</source>
            <translation>{} が空です。ミッションファイルを書き出すフォルダを指定してください。</translation>
        </message>
        <message>
            <source>{} ({}) cannot be written: choose a folder you can write to (e.g. in your home folder).</source>
            <translation>{}（{}）に書き込めません。書き込めるフォルダを選んでください（例: ホームフォルダ内）。</translation>
        </message>
        <message>
            <source>{} ({}) already holds the mission files of a different plan ({}): choose an empty folder, or set OVERWRITE to replace them.</source>
            <translation>{}（{}）には別の計画のミッションファイル（{}）があります。空のフォルダを選ぶか、OVERWRITE を設定して置き換えてください。</translation>
        </message>
        <message>
            <source>Wrote {} files for {} sorties into {}.</source>
            <translation>{1} 回の飛行のファイル {0} 個を {2} に書き出しました。</translation>
        </message>
        <message>
            <source>GDAL could not create {}.</source>
            <translation>GDAL が {} を作成できませんでした。</translation>
        </message>
        <message>
            <source>{} sorties exported ({} firmware, spray {:g} m, transit {:g} m, cruise {:g} m/s); mission items per sortie {}–{}; mission start {}.</source>
            <translation>{} 回の飛行を書き出しました（{} ファームウェア、散布 {:g} m、移動 {:g} m、巡航 {:g} m/s）。飛行あたりのミッション項目 {}–{}、作業開始 {}。</translation>
        </message>
        <message>
            <source>{} sorties have more than {} mission items (most: {}, {}): a flight controller without an SD card may not hold them all; check that the upload completes (ArduPilot keeps missions on the SD card where it has one).</source>
            <translation>{0} 回の飛行でミッション項目が {1} を超えます（最多: {2}、{3}）。SD カードのないフライトコントローラーではすべて保持できないことがあります。アップロードが完了することを確認してください（ArduPilot は SD カードがあればミッションをそこに保存します）。</translation>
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
            <source>{} ({}) cannot be created ({}): choose a folder you can write to.</source>
            <translation>{}（{}）を作成できません（{}）。書き込めるフォルダを選んでください。</translation>
        </message>
        <message>
            <source>Farm attribute of the fields (one mission per farm; DEPOT and ROADS may carry it too)</source>
            <translation>圃場の農場属性（農場ごとに1ミッション。DEPOTとROADSにも同じ属性を付けられます）</translation>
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
            <source>farm {}: ground-station files in {}</source>
            <translation>農場 {}：地上局ファイルは {} にあります</translation>
        </message>
        <message>
            <source>farm {}: {}</source>
            <translation>農場 {}: {}</translation>
        </message>
        <message>
            <source> (not planned: {})</source>
            <translation>（計画できなかった農場: {}）</translation>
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
            <source>No-spray areas</source>
            <translation>散布しない区域</translation>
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
            <source>Mission time against its bound</source>
            <translation>作業時間と下限の比較</translation>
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
            <source>Battery cycles (needed: fly on into the next sub-area when battery, tank and radio allow; subarea: the paper's one sub-area per cycle)</source>
            <translation>バッテリーサイクル（needed: バッテリー・タンク・無線が許す限り次の区画へ続けて飛行、subarea: 論文どおり 1 区画 1 サイクル）</translation>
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
            <source>CYCLE must be one of {} (got {!r}).</source>
            <translation>CYCLE は {} のいずれかにしてください（指定値: {!r}）。</translation>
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
            <source>{} sub-areas, {} sorties; mission {:.2f} h (lower bound {:.2f} h; {:.3f} × T* = {:.2f} h); coverage {:.4f}; transit share {:.3f}; planned in {:.1f} s; plan checker: all checks passed.</source>
            <translation>作業区画 {}、飛行 {} 回。作業時間 {:.2f} 時間（下限 {:.2f} 時間、T* の {:.3f} 倍、T* = {:.2f} 時間）、被覆率 {:.4f}、移動の割合 {:.3f}、計画 {:.1f} 秒。計画チェック: すべて合格。</translation>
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
            <source>No-fly areas (buildings, woods, power lines)</source>
            <translation>飛行禁止区域（建物、林、電線）</translation>
        </message>
        <message>
            <source>Roads (lines with a highway attribute)</source>
            <translation>道路（highway 属性のある線）</translation>
        </message>
        <message>
            <source>Depot (car start and end)</source>
            <translation>デポ（車両の出発・帰着地点）</translation>
        </message>
        <message>
            <source>UAV paths (M = s since start)</source>
            <translation>UAV の経路（M = 開始からの秒）</translation>
        </message>
        <message>
            <source>Car route (M = s since start)</source>
            <translation>車両の経路（M = 開始からの秒）</translation>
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
            <source>Sub-area %1</source>
            <translation>作業区画 %1</translation>
        </message>
        <message>
            <source>Sub-area %1 (visit %2)</source>
            <translation>作業区画 %1（訪問 %2 番目）</translation>
        </message>
        <message>
            <source>takeoff</source>
            <translation>離陸</translation>
        </message>
        <message>
            <source>landing</source>
            <translation>着陸</translation>
        </message>
        <message>
            <source>No-spray obstacle</source>
            <translation>散布禁止区域</translation>
        </message>
        <message>
            <source>No-fly area and its clearance</source>
            <translation>飛行禁止区域とその離隔距離</translation>
        </message>
        <message>
            <source>Walled in by no-fly areas</source>
            <translation>飛行禁止区域に囲まれて届かない部分</translation>
        </message>
        <message>
            <source>%1: planned</source>
            <translation>%1: 計画済み</translation>
        </message>
        <message>
            <source>%1: not planned</source>
            <translation>%1: 計画できず</translation>
        </message>
        <message>
            <source>The style file {} is missing from the plugin: {} keeps QGIS's default look.</source>
            <translation>スタイルファイル {} がプラグインにありません。{} は QGIS の既定の表示のままです。</translation>
        </message>
    </context>
</TS>
