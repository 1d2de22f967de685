<?xml version="1.0" encoding="UTF-8"?>
<!--
 Copyright (c) 2026 The LiveMail authors

 Permission to use, copy, modify, and distribute this software for any
 purpose with or without fee is hereby granted, provided that the above
 copyright notice and this permission notice appear in all copies.

 THE SOFTWARE IS PROVIDED "AS IS" AND THE AUTHOR DISCLAIMS ALL WARRANTIES
 WITH REGARD TO THIS SOFTWARE INCLUDING ALL IMPLIED WARRANTIES OF
 MERCHANTABILITY AND FITNESS. IN NO EVENT SHALL THE AUTHOR BE LIABLE FOR
 ANY SPECIAL, DIRECT, INDIRECT, OR CONSEQUENTIAL DAMAGES OR ANY DAMAGES
 WHATSOEVER RESULTING FROM LOSS OF USE, DATA OR PROFITS, WHETHER IN AN
 ACTION OF CONTRACT, NEGLIGENCE OR OTHER TORTIOUS ACTION, ARISING OUT OF
 OR IN CONNECTION WITH THE USE OR PERFORMANCE OF THIS SOFTWARE.

 Page documents (wml/README) to XHTML Mobile Profile 1.2 pages, valid
 against XHTML Basic 1.1 (the W3C profile MP 1.2 was aligned with).
-->
<xsl:stylesheet version="1.0"
    xmlns:xsl="http://www.w3.org/1999/XSL/Transform"
    xmlns="http://www.w3.org/1999/xhtml">

<xsl:output method="xml" encoding="UTF-8" indent="no"
    doctype-public="-//WAPFORUM//DTD XHTML Mobile 1.2//EN"
    doctype-system="http://www.openmobilealliance.org/tech/DTD/xhtml-mobile12.dtd"/>

<xsl:strip-space elements="*"/>

<xsl:template name="url">
	<xsl:param name="path"/>
	<xsl:param name="query" select="''"/>
	<xsl:value-of select="concat(/page/@base, $path)"/>
	<xsl:if test="$query != '' or /page/@session">
		<xsl:text>?</xsl:text>
		<xsl:value-of select="$query"/>
		<xsl:if test="$query != '' and /page/@session">&amp;</xsl:if>
		<xsl:if test="/page/@session">
			<xsl:value-of select="concat('s=', /page/@session)"/>
		</xsl:if>
	</xsl:if>
</xsl:template>

<xsl:template name="link">
	<xsl:param name="path"/>
	<xsl:param name="query" select="''"/>
	<xsl:param name="label"/>
	<a>
		<xsl:attribute name="href">
			<xsl:call-template name="url">
				<xsl:with-param name="path" select="$path"/>
				<xsl:with-param name="query" select="$query"/>
			</xsl:call-template>
		</xsl:attribute>
		<xsl:value-of select="$label"/>
	</a>
</xsl:template>

<xsl:template name="title">
	<xsl:choose>
		<xsl:when test="/page/@name = 'home'">LiveMail</xsl:when>
		<xsl:when test="/page/@name = 'signin'">Sign in</xsl:when>
		<xsl:when test="/page/@name = 'signup'">Sign up</xsl:when>
		<xsl:when test="/page/@name = 'verify'">Your code</xsl:when>
		<xsl:when test="/page/@name = 'characters'">Characters</xsl:when>
		<xsl:when test="/page/@name = 'compose'">New message</xsl:when>
		<xsl:when test="/page/@name = 'progress'">Sending</xsl:when>
		<xsl:when test="/page/@name = 'message' and
		    /page/message/@preview">Preview</xsl:when>
		<xsl:when test="/page/@name = 'message'">Message</xsl:when>
		<xsl:when test="/page/@name = 'inbox'">Inbox</xsl:when>
		<xsl:when test="/page/@name = 'outbox'">Sent</xsl:when>
		<xsl:when test="/page/@name = 'create'">New character</xsl:when>
		<xsl:when test="/page/@name = 'mask'">Place the points</xsl:when>
		<xsl:otherwise>LiveMail</xsl:otherwise>
	</xsl:choose>
</xsl:template>

<xsl:template match="/page">
	<html xml:lang="en">
		<head>
			<title><xsl:call-template name="title"/></title>
			<xsl:if test="@name = 'progress' and message/@refresh">
				<meta http-equiv="refresh">
					<xsl:attribute name="content">
						<xsl:value-of
						    select="concat(message/@refresh, ';url=')"/>
						<xsl:call-template name="url">
							<xsl:with-param name="path"
							    select="concat('/p/', message/@token)"/>
						</xsl:call-template>
					</xsl:attribute>
				</meta>
			</xsl:if>
		</head>
		<body>
			<h1><xsl:call-template name="title"/></h1>
			<xsl:apply-templates select="notice"/>
			<xsl:apply-templates select="." mode="body"/>
			<xsl:if test="@name != 'home'">
				<p>
					<xsl:call-template name="link">
						<xsl:with-param name="path" select="'/'"/>
						<xsl:with-param name="label" select="'Home'"/>
					</xsl:call-template>
				</p>
			</xsl:if>
		</body>
	</html>
</xsl:template>

<xsl:template match="notice">
	<p><strong><xsl:value-of select="."/></strong></p>
</xsl:template>

<xsl:template name="action">
	<xsl:param name="path"/>
	<xsl:param name="query" select="''"/>
	<xsl:attribute name="action">
		<xsl:call-template name="url">
			<xsl:with-param name="path" select="$path"/>
			<xsl:with-param name="query" select="$query"/>
		</xsl:call-template>
	</xsl:attribute>
	<xsl:attribute name="method">post</xsl:attribute>
</xsl:template>

<xsl:template name="csrf">
	<xsl:if test="/page/@csrf">
		<input type="hidden" name="csrf" value="{/page/@csrf}"/>
	</xsl:if>
</xsl:template>

<xsl:template match="page[@name = 'home']" mode="body">
	<p>Talking faces for your phone.</p>
	<ul>
		<li>
			<xsl:call-template name="link">
				<xsl:with-param name="path" select="'/c'"/>
				<xsl:with-param name="label" select="'Characters'"/>
			</xsl:call-template>
		</li>
		<xsl:choose>
			<xsl:when test="@user">
				<li>
					<xsl:call-template name="link">
						<xsl:with-param name="path" select="'/inbox'"/>
						<xsl:with-param name="label" select="'Inbox'"/>
					</xsl:call-template>
				</li>
				<li>
					<xsl:call-template name="link">
						<xsl:with-param name="path" select="'/outbox'"/>
						<xsl:with-param name="label" select="'Sent'"/>
					</xsl:call-template>
				</li>
				<li>
					<xsl:call-template name="link">
						<xsl:with-param name="path" select="'/create'"/>
						<xsl:with-param name="label"
						    select="'New character'"/>
					</xsl:call-template>
				</li>
			</xsl:when>
			<xsl:otherwise>
				<li>
					<xsl:call-template name="link">
						<xsl:with-param name="path" select="'/signin'"/>
						<xsl:with-param name="label" select="'Sign in'"/>
					</xsl:call-template>
				</li>
				<li>
					<xsl:call-template name="link">
						<xsl:with-param name="path" select="'/signup'"/>
						<xsl:with-param name="label" select="'Sign up'"/>
					</xsl:call-template>
				</li>
			</xsl:otherwise>
		</xsl:choose>
	</ul>
	<xsl:if test="@user">
		<form>
			<xsl:call-template name="action">
				<xsl:with-param name="path" select="'/signout'"/>
			</xsl:call-template>
			<p>
				<xsl:value-of select="@user"/>
				<xsl:text> </xsl:text>
				<xsl:call-template name="csrf"/>
				<input type="submit" value="Sign out"/>
			</p>
		</form>
	</xsl:if>
</xsl:template>

<xsl:template match="page[@name = 'signin' or @name = 'signup']"
    mode="body">
	<xsl:variable name="f" select="signin | signup"/>
	<form>
		<xsl:call-template name="action">
			<xsl:with-param name="path" select="concat('/', @name)"/>
		</xsl:call-template>
		<p>
			<xsl:text>Phone number:</xsl:text><br/>
			<input type="text" name="n" maxlength="16"
			    value="{$f/@msisdn}"/><br/>
			<xsl:text>PIN:</xsl:text><br/>
			<input type="password" name="pin" maxlength="8"/><br/>
			<xsl:call-template name="csrf"/>
			<input type="submit">
				<xsl:attribute name="value">
					<xsl:call-template name="title"/>
				</xsl:attribute>
			</input>
		</p>
	</form>
</xsl:template>

<xsl:template match="page[@name = 'verify']" mode="body">
	<form>
		<xsl:call-template name="action">
			<xsl:with-param name="path" select="'/verify'"/>
			<xsl:with-param name="query" select="concat('n=', verify/@q)"/>
		</xsl:call-template>
		<p>
			<xsl:text>We sent a code to </xsl:text>
			<xsl:value-of select="verify/@msisdn"/>
			<xsl:text>.</xsl:text><br/>
			<xsl:text>Code:</xsl:text><br/>
			<input type="text" name="code" maxlength="8"/><br/>
			<xsl:call-template name="csrf"/>
			<input type="submit" value="Confirm"/>
		</p>
	</form>
</xsl:template>

<xsl:template name="thumb">
	<img alt="">
		<xsl:attribute name="src">
			<xsl:call-template name="url">
				<xsl:with-param name="path" select="concat('/c/',
				    @id, '/preview.', @thumb)"/>
			</xsl:call-template>
		</xsl:attribute>
	</img>
</xsl:template>

<xsl:template match="page[@name = 'characters']" mode="body">
	<xsl:choose>
		<xsl:when test="list/character">
			<ul>
				<xsl:for-each select="list/character">
					<li>
						<a>
							<xsl:attribute name="href">
								<xsl:call-template name="url">
									<xsl:with-param name="path"
									    select="'/compose'"/>
									<xsl:with-param name="query"
									    select="concat('c=', @id)"/>
								</xsl:call-template>
							</xsl:attribute>
							<xsl:if test="@thumb">
								<xsl:call-template name="thumb"/>
							</xsl:if>
							<xsl:value-of select="@name"/>
						</a>
					</li>
				</xsl:for-each>
			</ul>
		</xsl:when>
		<xsl:otherwise><p>No characters yet.</p></xsl:otherwise>
	</xsl:choose>
	<xsl:call-template name="pager"/>
</xsl:template>

<xsl:template name="pager">
	<xsl:if test="list/@next or list/@prev">
		<p>
			<xsl:if test="list/@prev">
				<xsl:call-template name="link">
					<xsl:with-param name="path"
					    select="concat('/', /page/@path)"/>
					<xsl:with-param name="query"
					    select="concat('o=', list/@prev)"/>
					<xsl:with-param name="label" select="'Previous'"/>
				</xsl:call-template>
				<xsl:text> </xsl:text>
			</xsl:if>
			<xsl:if test="list/@next">
				<xsl:call-template name="link">
					<xsl:with-param name="path"
					    select="concat('/', /page/@path)"/>
					<xsl:with-param name="query"
					    select="concat('o=', list/@next)"/>
					<xsl:with-param name="label" select="'More'"/>
				</xsl:call-template>
			</xsl:if>
		</p>
	</xsl:if>
</xsl:template>

<xsl:template match="page[@name = 'compose']" mode="body">
	<xsl:choose>
		<xsl:when test="compose/character">
			<xsl:variable name="c" select="compose/character"/>
			<form>
				<xsl:call-template name="action">
					<xsl:with-param name="path" select="'/send'"/>
					<xsl:with-param name="query"
					    select="concat('c=', $c/@id)"/>
				</xsl:call-template>
				<p>
					<xsl:for-each select="$c[@thumb]">
						<xsl:call-template name="thumb"/>
					</xsl:for-each>
					<xsl:value-of select="$c/@name"/><br/>
					<xsl:text>To (phone or e-mail):</xsl:text><br/>
					<input type="text" name="to" maxlength="254"
					    value="{compose/@to}"/><br/>
					<xsl:text>Text:</xsl:text><br/>
					<textarea name="text" rows="3" cols="20">
						<xsl:value-of select="compose/@text"/>
					</textarea><br/>
					<xsl:text>Voice:</xsl:text><br/>
					<select name="voice">
						<option value="">The usual voice</option>
						<xsl:for-each select="compose/voice">
							<option value="{@id}">
								<xsl:if test="@id = ../@voice">
									<xsl:attribute name="selected">selected</xsl:attribute>
								</xsl:if>
								<xsl:value-of select="@label"/>
							</option>
						</xsl:for-each>
					</select><br/>
					<xsl:call-template name="csrf"/>
					<input type="submit" value="Send"/>
					<xsl:text> </xsl:text>
					<input type="submit" name="preview" value="Preview"/>
				</p>
			</form>
		</xsl:when>
		<xsl:when test="not(/page/@user)">
			<p>
				<xsl:call-template name="link">
					<xsl:with-param name="path" select="'/signin'"/>
					<xsl:with-param name="label" select="'Sign in'"/>
				</xsl:call-template>
			</p>
		</xsl:when>
		<xsl:otherwise>
			<p>
				<xsl:text>Pick a character first: </xsl:text>
				<xsl:call-template name="link">
					<xsl:with-param name="path" select="'/c'"/>
					<xsl:with-param name="label" select="'Characters'"/>
				</xsl:call-template>
			</p>
		</xsl:otherwise>
	</xsl:choose>
</xsl:template>

<xsl:template name="state">
	<xsl:param name="m"/>
	<xsl:choose>
		<xsl:when test="$m/@state = 'queued'">Waiting</xsl:when>
		<xsl:when test="$m/@state = 'rendering'">
			<xsl:value-of select="concat('Rendering ',
			    $m/@progress, '%')"/>
		</xsl:when>
		<xsl:when test="$m/@state = 'ready'">Ready</xsl:when>
		<xsl:otherwise>Failed</xsl:otherwise>
	</xsl:choose>
</xsl:template>

<xsl:template match="page[@name = 'progress']" mode="body">
	<p>
		<xsl:call-template name="state">
			<xsl:with-param name="m" select="message"/>
		</xsl:call-template>
		<xsl:if test="message/@reason != ''">
			<br/><xsl:value-of select="message/@reason"/>
		</xsl:if>
	</p>
	<p>
		<xsl:call-template name="link">
			<xsl:with-param name="path"
			    select="concat('/m/', message/@token)"/>
			<xsl:with-param name="label" select="'View message'"/>
		</xsl:call-template>
	</p>
</xsl:template>

<xsl:template match="page[@name = 'message']" mode="body">
	<xsl:variable name="m" select="message"/>
	<xsl:variable name="u" select="concat(/page/@base, '/m/', $m/@token)"/>
	<!-- A preview's media are its sender's only: a phone without
	     cookies needs its session on them too. -->
	<xsl:variable name="sq">
		<xsl:if test="$m/@preview and /page/@session">
			<xsl:value-of select="concat('?s=', /page/@session)"/>
		</xsl:if>
	</xsl:variable>
	<p>
		<xsl:choose>
			<xsl:when test="$m/media[@kind = 'gif']">
				<img alt="{$m/@character}" src="{$u}.gif{$sq}"/>
			</xsl:when>
			<xsl:otherwise>
				<xsl:value-of select="concat($m/@character, ': ')"/>
				<xsl:call-template name="state">
					<xsl:with-param name="m" select="$m"/>
				</xsl:call-template>
			</xsl:otherwise>
		</xsl:choose>
	</p>
	<p><xsl:value-of select="$m/text"/></p>
	<xsl:if test="$m/media[@kind = '3gp' or @kind = 'mp4']">
		<p>
			<xsl:if test="$m/media[@kind = '3gp']">
				<a href="{$u}.3gp{$sq}" type="video/3gpp">Video (3GP)</a>
			</xsl:if>
			<xsl:if test="$m/media[@kind = '3gp'] and
			    $m/media[@kind = 'mp4']">
				<xsl:text> </xsl:text>
			</xsl:if>
			<xsl:if test="$m/media[@kind = 'mp4']">
				<a href="{$u}.mp4{$sq}" type="video/mp4">Video (MP4)</a>
			</xsl:if>
		</p>
	</xsl:if>
	<xsl:if test="$m/@preview">
		<!-- A preview: not sent yet; Send it as shown, or Edit it. -->
		<p><xsl:value-of select="concat('Not sent yet. To ', $m/@to,
		    ', voice ', $m/@voice, '.')"/></p>
		<form>
			<xsl:call-template name="action">
				<xsl:with-param name="path"
				    select="concat('/m/', $m/@token, '/send')"/>
			</xsl:call-template>
			<p>
				<xsl:call-template name="csrf"/>
				<input type="submit" value="Send"/>
				<xsl:text> </xsl:text>
				<xsl:call-template name="link">
					<xsl:with-param name="path"
					    select="concat('/m/', $m/@token, '/edit')"/>
					<xsl:with-param name="label" select="'Edit'"/>
				</xsl:call-template>
			</p>
		</form>
	</xsl:if>
	<xsl:if test="$m/delivery">
		<ul>
			<xsl:for-each select="$m/delivery">
				<li>
					<xsl:call-template name="delivery">
						<xsl:with-param name="to" select="1"/>
					</xsl:call-template>
				</li>
			</xsl:for-each>
		</ul>
	</xsl:if>
</xsl:template>

<!-- A delivery of a message (its sender sees them): channel and state. -->
<xsl:template name="delivery">
	<xsl:param name="to" select="0"/>
	<xsl:choose>
		<xsl:when test="@channel = 'sms'">SMS</xsl:when>
		<xsl:when test="@channel = 'wappush'">WAP Push</xsl:when>
		<xsl:when test="@channel = 'mms'">MMS</xsl:when>
		<xsl:when test="@channel = 'email'">E-mail</xsl:when>
		<xsl:when test="@channel = 'link'">Link</xsl:when>
		<xsl:otherwise><xsl:value-of select="@channel"/></xsl:otherwise>
	</xsl:choose>
	<xsl:if test="$to and @address != ''">
		<xsl:value-of select="concat(' to ', @address)"/>
	</xsl:if>
	<xsl:text>: </xsl:text>
	<xsl:choose>
		<xsl:when test="@state = 'waiting' and @attempts &gt; 0">
			<xsl:value-of select="concat('Waiting, ', @attempts,
			    ' tries')"/>
		</xsl:when>
		<xsl:when test="@state = 'waiting'">Waiting</xsl:when>
		<xsl:when test="@state = 'sending'">Sending</xsl:when>
		<xsl:when test="@state = 'sent'">Sent</xsl:when>
		<xsl:when test="@state = 'delivered'">Delivered</xsl:when>
		<xsl:when test="@state = 'failed'">Failed</xsl:when>
		<xsl:otherwise><xsl:value-of select="@state"/></xsl:otherwise>
	</xsl:choose>
	<xsl:if test="@reason != ''">
		<xsl:value-of select="concat(' (', @reason, ')')"/>
	</xsl:if>
</xsl:template>

<xsl:template match="page[@name = 'inbox' or @name = 'outbox']"
    mode="body">
	<xsl:choose>
		<xsl:when test="list/message">
			<ul>
				<xsl:for-each select="list/message">
					<li>
						<xsl:call-template name="link">
							<xsl:with-param name="path"
							    select="concat('/m/', @token)"/>
							<xsl:with-param name="label"
							    select="concat(@character, ': ',
							    @excerpt)"/>
						</xsl:call-template>
						<xsl:if test="@to">
							<xsl:value-of select="concat(' (', @to, ')')"/>
						</xsl:if>
						<xsl:for-each select="delivery">
							<br/>
							<xsl:call-template name="delivery"/>
						</xsl:for-each>
					</li>
				</xsl:for-each>
			</ul>
		</xsl:when>
		<xsl:otherwise><p>No messages.</p></xsl:otherwise>
	</xsl:choose>
	<xsl:call-template name="pager"/>
</xsl:template>

<!--
 Character creation on the phone (wml/README, "The phone editor"): the
 upload form, then the mask drawn on the photo as an image with links
 that pick a point and move it by a small or a large step.
-->
<xsl:template match="page[@name = 'create']" mode="body">
	<xsl:variable name="c" select="create"/>
	<xsl:choose>
		<xsl:when test="/page/@user">
			<form enctype="multipart/form-data">
				<xsl:call-template name="action">
					<xsl:with-param name="path" select="'/create'"/>
				</xsl:call-template>
				<p>
					<xsl:text>Name:</xsl:text><br/>
					<input type="text" name="name" maxlength="63"
					    value="{$c/@name}"/><br/>
					<xsl:value-of select="concat('Photo of a face (',
					    $c/@max, ' at most):')"/><br/>
					<input type="file" name="photo"
					    accept="image/*"/><br/>
					<input type="checkbox" name="public" value="1">
						<xsl:if test="$c/@public = '1'">
							<xsl:attribute name="checked">checked</xsl:attribute>
						</xsl:if>
					</input>
					<xsl:text> Anyone may use it</xsl:text><br/>
					<xsl:text>Its voice:</xsl:text><br/>
					<select name="voice">
						<option value="">The usual voice</option>
						<xsl:for-each select="$c/voice">
							<option value="{@id}">
								<xsl:if test="@id = ../@voice">
									<xsl:attribute name="selected">selected</xsl:attribute>
								</xsl:if>
								<xsl:value-of select="@label"/>
							</option>
						</xsl:for-each>
					</select><br/>
					<xsl:call-template name="csrf"/>
					<input type="submit" value="Upload"/>
				</p>
			</form>
		</xsl:when>
		<xsl:otherwise>
			<p>
				<xsl:call-template name="link">
					<xsl:with-param name="path" select="'/signin'"/>
					<xsl:with-param name="label" select="'Sign in'"/>
				</xsl:call-template>
			</p>
		</xsl:otherwise>
	</xsl:choose>
	<xsl:if test="$c/@mms">
		<p>
			<xsl:value-of select="concat('No upload on your phone? Send ',
			    'the photo by MMS to ', $c/@mms, '.')"/>
		</p>
	</xsl:if>
</xsl:template>

<!-- A nudge link: label, dx, dy (photo pixels). -->
<xsl:template name="nudge">
	<xsl:param name="label"/>
	<xsl:param name="dx" select="0"/>
	<xsl:param name="dy" select="0"/>
	<xsl:variable name="m" select="/page/mask"/>
	<xsl:call-template name="link">
		<xsl:with-param name="path"
		    select="concat('/create/', $m/@token, '/nudge')"/>
		<xsl:with-param name="query" select="concat('p=', $m/view/@sel,
		    '&amp;dx=', $dx, '&amp;dy=', $dy)"/>
		<xsl:with-param name="label" select="$label"/>
	</xsl:call-template>
</xsl:template>

<xsl:template match="page[@name = 'mask']" mode="body">
	<xsl:variable name="m" select="mask"/>
	<xsl:variable name="v" select="$m/view"/>
	<xsl:variable name="s" select="$v/@small"/>
	<xsl:variable name="l" select="$v/@large"/>
	<xsl:if test="$m/@detected = '0'">
		<p><strong>No face found, place the points.</strong></p>
	</xsl:if>
	<p>
		<img width="{$v/@w}" height="{$v/@h}"
		    alt="The points on your photo">
			<xsl:attribute name="src">
				<xsl:call-template name="url">
					<xsl:with-param name="path"
					    select="concat('/create/', $m/@token,
					    '/view')"/>
					<xsl:with-param name="query"
					    select="concat('p=', $v/@sel, '&amp;v=',
					    $v/@seq)"/>
				</xsl:call-template>
			</xsl:attribute>
		</img>
	</p>
	<xsl:choose>
		<xsl:when test="$v/@sel">
			<p>
				<xsl:variable name="pt"
				    select="$m/point[@id = $v/@sel]"/>
				<xsl:value-of select="concat('Moving ', $v/@sel, ' ',
				    $v/@selname, ' (red, at ', round($pt/@x), ',',
				    round($pt/@y), ') by ', $s, ' or ', $l,
				    ' px:')"/><br/>
				<xsl:call-template name="nudge">
					<xsl:with-param name="label" select="'Up'"/>
					<xsl:with-param name="dy" select="-$s"/>
				</xsl:call-template>
				<xsl:text> </xsl:text>
				<xsl:call-template name="nudge">
					<xsl:with-param name="label" select="'UP'"/>
					<xsl:with-param name="dy" select="-$l"/>
				</xsl:call-template>
				<xsl:text> | </xsl:text>
				<xsl:call-template name="nudge">
					<xsl:with-param name="label" select="'Down'"/>
					<xsl:with-param name="dy" select="$s"/>
				</xsl:call-template>
				<xsl:text> </xsl:text>
				<xsl:call-template name="nudge">
					<xsl:with-param name="label" select="'DOWN'"/>
					<xsl:with-param name="dy" select="$l"/>
				</xsl:call-template>
				<br/>
				<xsl:call-template name="nudge">
					<xsl:with-param name="label" select="'Left'"/>
					<xsl:with-param name="dx" select="-$s"/>
				</xsl:call-template>
				<xsl:text> </xsl:text>
				<xsl:call-template name="nudge">
					<xsl:with-param name="label" select="'LEFT'"/>
					<xsl:with-param name="dx" select="-$l"/>
				</xsl:call-template>
				<xsl:text> | </xsl:text>
				<xsl:call-template name="nudge">
					<xsl:with-param name="label" select="'Right'"/>
					<xsl:with-param name="dx" select="$s"/>
				</xsl:call-template>
				<xsl:text> </xsl:text>
				<xsl:call-template name="nudge">
					<xsl:with-param name="label" select="'RIGHT'"/>
					<xsl:with-param name="dx" select="$l"/>
				</xsl:call-template>
			</p>
		</xsl:when>
		<xsl:otherwise>
			<p>Pick a point to move it:</p>
		</xsl:otherwise>
	</xsl:choose>
	<form>
		<xsl:call-template name="action">
			<xsl:with-param name="path"
			    select="concat('/create/', $m/@token)"/>
		</xsl:call-template>
		<p>
			<input type="hidden" name="draft" value="1"/>
			<xsl:call-template name="csrf"/>
			<input type="submit">
				<xsl:attribute name="value">
					<xsl:value-of select="concat('Create ', $m/@name)"/>
				</xsl:attribute>
			</input>
		</p>
	</form>
	<ol>
		<xsl:for-each select="$m/point">
			<li>
				<xsl:choose>
					<xsl:when test="@id = $v/@sel">
						<strong>
							<xsl:value-of select="concat(@id, ' ',
							    @name)"/>
						</strong>
					</xsl:when>
					<xsl:otherwise>
						<xsl:call-template name="link">
							<xsl:with-param name="path"
							    select="concat('/create/',
							    $m/@token)"/>
							<xsl:with-param name="query"
							    select="concat('p=', @id)"/>
							<xsl:with-param name="label"
							    select="concat(@id, ' ', @name)"/>
						</xsl:call-template>
					</xsl:otherwise>
				</xsl:choose>
			</li>
		</xsl:for-each>
	</ol>
</xsl:template>

<xsl:template match="page" mode="body"/>

</xsl:stylesheet>
