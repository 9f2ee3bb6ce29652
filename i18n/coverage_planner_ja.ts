<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="ja_JP">
<context>
    <name>CoveragePlanner</name>
    <message><source>Coverage planning</source><translation>散布計画</translation></message>
    <message><source>Generate spray trails</source><translation>散布経路の生成</translation></message>
    <message><source>Fields</source><translation>圃場</translation></message>
    <message><source>No-spray obstacles</source><translation>散布禁止区域</translation></message>
    <message><source>Swath width (m)</source><translation>散布幅 (m)</translation></message>
    <message><source>Pattern</source><translation>経路パターン</translation></message>
    <message><source>Trails</source><translation>散布経路</translation></message>
    <message><source>Partition farm into sub-areas</source><translation>作業区画への分割</translation></message>
    <message><source>Plan UAV paths</source><translation>UAV 飛行経路の計画</translation></message>
    <message><source>Route the car</source><translation>車両経路の計画</translation></message>
    <message><source>Plan the whole mission</source><translation>作業全体の計画</translation></message>
    <message><source>Sub-areas</source><translation>作業区画</translation></message>
    <message><source>Roads</source><translation>道路</translation></message>
</context>
</TS>
