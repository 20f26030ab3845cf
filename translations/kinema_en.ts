<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="en_US">
<context>
    <name>QObject</name>
    <message numerus="yes">
        <source>%n frame(s)</source>
        <translation>
            <numerusform>%n frame</numerusform>
            <numerusform>%n frames</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>kinema::ui::ChartView</name>
    <message numerus="yes">
        <source>%n key(s) copied. Ctrl+V pastes them at the current time.</source>
        <translation>
            <numerusform>%n key copied. Ctrl+V pastes it at the current time.</numerusform>
            <numerusform>%n keys copied. Ctrl+V pastes them at the current time.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n key(s) pasted at the current time.</source>
        <translation>
            <numerusform>%n key pasted at the current time.</numerusform>
            <numerusform>%n keys pasted at the current time.</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>kinema::ui::DeviationTableModel</name>
    <message numerus="yes">
        <source>&lt;br&gt;%n frame(s) outside (%1 %), </source>
        <translation>
            <numerusform>&lt;br&gt;%n frame outside (%1 %), </numerusform>
            <numerusform>&lt;br&gt;%n frames outside (%1 %), </numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n episode(s):</source>
        <translation>
            <numerusform>%n episode:</numerusform>
            <numerusform>%n episodes:</numerusform>
        </translation>
    </message>
</context>
</TS>
