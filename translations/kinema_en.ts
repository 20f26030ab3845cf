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
    <message numerus="yes">
        <source>%n cycle(s)</source>
        <translation>
            <numerusform>%n cycle</numerusform>
            <numerusform>%n cycles</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source> (the first %n frame(s) are a reference pose)</source>
        <translation>
            <numerusform> (the first frame is a reference pose)</numerusform>
            <numerusform> (the first %n frames are a reference pose)</numerusform>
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
<context>
    <name>kinema::ui::FileInfoPanel</name>
    <message numerus="yes">
        <source>no: %n edit(s) undone since opened</source>
        <translation>
            <numerusform>no: %n edit undone since opened</numerusform>
            <numerusform>no: %n edits undone since opened</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>no: %n edit(s) undone since saved as %1</source>
        <translation>
            <numerusform>no: %n edit undone since saved as %1</numerusform>
            <numerusform>no: %n edits undone since saved as %1</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>no: %n edit(s) not saved yet</source>
        <translation>
            <numerusform>no: %n edit not saved yet</numerusform>
            <numerusform>no: %n edits not saved yet</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>no: %n edit(s) since saved as %1</source>
        <translation>
            <numerusform>no: %n edit since saved as %1</numerusform>
            <numerusform>no: %n edits since saved as %1</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n value(s)</source>
        <translation>
            <numerusform>%n value</numerusform>
            <numerusform>%n values</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n frame(s)</source>
        <translation>
            <numerusform>%n frame</numerusform>
            <numerusform>%n frames</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>kinema::ui::GaitPanel</name>
    <message numerus="yes">
        <source>%n cycle(s)</source>
        <translation>
            <numerusform>%n cycle</numerusform>
            <numerusform>%n cycles</numerusform>
        </translation>
    </message>
</context>
</TS>
