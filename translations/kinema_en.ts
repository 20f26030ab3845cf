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
